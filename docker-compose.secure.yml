# Secured compose run: every container with its role's secure profile from a swarm-security folder
# (mounted read-only at /opt/swarm/security from $SWARM_SECURITY_DIR, default ./out/security; make it
# with `swarm-security init out/security --base deploy/dds/<the transport profile>`).
# Use:       docker-compose -f docker-compose.yml -f docker-compose.secure.yml --profile sim up
# Validate:  the same with `config` (tests/deploy checks it)
# The profiles name their files by absolute path: write them for the path inside the containers,
#   swarm-security profiles out/security --base deploy/dds/lab-multicast.xml --at /opt/swarm/security
services:
  recorder:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/recorder.xml
  planner:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/planner.xml
  optimizer:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/optimizer.xml
  monitor:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/monitor.xml
  localization-sim:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/localization.xml
  gateway-sim:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/gateway.xml
  rssi-sim:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/rssi.xml
  localization-vicon:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/localization.xml
  gateway-xbee:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/gateway.xml
  rssi-xbee:
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/swarm/security/profiles/rssi.xml
