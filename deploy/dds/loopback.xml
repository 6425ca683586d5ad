<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Default DDS profile of the project: all traffic stays on this host.
  - no built-in transports (they would announce by multicast on every interface);
  - shared memory between processes, plus UDPv4 bound to 127.0.0.1 only. Every participant
    announces the UDP locator below as its default unicast locator, so user data goes over UDP on
    127.0.0.1 (a writer then never waits for a slow reader's shared-memory buffers); bounded types
    between typed endpoints also use Fast DDS's data sharing;
  - 4 MiB UDP socket buffers: with the kernel's default (208 KiB) a reader that is descheduled for
    a few milliseconds on a 2-core machine loses best-effort samples from 25 000 messages/s on
    (swarm-bench-recorder); 4 MiB carries 50 000/s. The kernel caps the request at
    net.core.rmem_max / wmem_max (a stock kernel's are 208 KiB; swarm-bench-recorder prints
    them): raise them with sysctl on a recorder's host for that rate;
  - discovery by unicast to 127.0.0.1 (maxInitialPeersRange 32: up to 32 participants per
    domain on one host find each other; the default of 4 would leave the fifth service alone);
    a new participant announces itself 20 times 50 ms apart: with 5 announcements, the last
    service to start (the optimizer) matched the others only after their next periodic
    announcement (1 s) in about half of the default searches, a second added to each of those.
  Tests, demos and CI use this file. Lab networks opt into a profile of their own (deploy/dds/lab-*.xml).
  QoS families (see libs/dds/include/swarm/dds/topics.hpp):
    sensor_*  best effort, keep last: high-rate streams where the newest value is what counts
    command_* reliable with a 20 ms heartbeat (the default 3 s heartbeat would stall an iteration
              for seconds after a lost packet)
    state_*   reliable, transient local, keep last 1 per key, 20 ms heartbeat: targets, plans,
              samples, robot status, swarm state, health; a late joiner or a restarted service gets
              the current state at once
  Every keyed topic (per robot) allows 1024 instances: Fast DDS's default of 10 would silently drop
  the samples of an 11th robot.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>swarm_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>swarm_udp_loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="swarm_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>swarm_shm</transport_id>
          <transport_id>swarm_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
            <initialAnnouncements>
              <count>20</count>
              <period><nanosec>50000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <data_writer profile_name="sensor_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>65536</max_samples><max_instances>1024</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="sensor_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>65536</max_samples><max_instances>1024</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>65536</max_samples><max_instances>1024</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="command_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>65536</max_samples><max_instances>1024</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- Depth 16 per instance, not 1: with keep-last-1 a reliable writer replaces a sample that a
         slow reader (the recorder) has not acknowledged yet, and the recording would miss it.
         Late joiners receive up to 16 past samples per instance; every consumer keeps the newest
         of its run and refuses older iterations. -->
    <data_writer profile_name="state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16384</max_samples><max_instances>1024</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="state_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16384</max_samples><max_instances>1024</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
    <!-- Observers (swarm-recorder, swarm-monitor): keep all, so nothing a burst brings is
         overwritten in the reader before the observer takes it (with keep-last 16 a 12-robot
         search at full speed lost recorded samples). Same reliability and durability as the
         families they observe, so they match the same writers. -->
    <data_reader profile_name="observer_sensor_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>262144</max_samples><max_instances>1024</max_instances><max_samples_per_instance>256</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <data_reader profile_name="observer_command_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>262144</max_samples><max_instances>1024</max_instances><max_samples_per_instance>256</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
    <data_reader profile_name="observer_state_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>262144</max_samples><max_instances>1024</max_instances><max_samples_per_instance>256</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
  </profiles>
</dds>
