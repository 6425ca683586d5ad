# One container per service, all from one image (deploy/Dockerfile: Debian 12, the project's own
# install script, the project built once). Host networking and the host's /dev/shm (ipc: host),
# because Fast DDS discovers over UDP on the host's interfaces and moves data through shared memory.
#
# Profiles (pick one; the services without a device backend belong to all three):
#   sim    simulated robots, simulated localization, simulated RSSI field: a whole search on one host
#   real   the lab's robots over XBee, Vicon localization, the XBee RF source measured by radio
#   mixed  real robots and Vicon, but the RSSI comes from the simulated field at the robots' real
#          poses (rehearses a search on the floor without an RF source)
# Run:       SWARM_RUN_ID=lab-$(date +%s) docker-compose --profile sim up
# Validate:  docker-compose --profile sim config   (tests/deploy checks every profile)
# Variables: SWARM_DOMAIN (DDS domain, default 0), SWARM_RUN_ID (stamped on every message; all
#            containers of one run must agree), SWARM_DDS_PROFILES (Fast DDS XML inside the image:
#            the loopback default keeps DDS on this host; a lab sets deploy/dds/lab-multicast.xml or
#            deploy/dds/lab-discovery-server.xml), SWARM_SECURITY_DIR (a folder made by swarm-security,
#            mounted read-only at /opt/swarm/security; add -f docker-compose.secure.yml to give
#            every container its role's secure profile; see README.md, Lab deployment).
x-service: &service
  image: pso-swarm:latest
  build:
    context: .
    dockerfile: deploy/Dockerfile
  network_mode: host
  ipc: host
  volumes:
    - /dev/shm:/dev/shm
    - ./out:/opt/swarm/out
    - "${SWARM_SECURITY_DIR:-./out/security}:/opt/swarm/security:ro"
  environment:
    SWARM_DOMAIN: "${SWARM_DOMAIN:-0}"
    FASTRTPS_DEFAULT_PROFILES_FILE: "/opt/swarm/${SWARM_DDS_PROFILES:-deploy/dds/loopback.xml}"
  restart: "no"

# Devices (XBee radios on USB serial) for the real gateway and the real RSSI service.
x-devices: &devices
  devices:
    - "${SWARM_XBEE_DEVICE:-/dev/ttyUSB0}:${SWARM_XBEE_DEVICE:-/dev/ttyUSB0}"

services:
  # --- every profile ---------------------------------------------------------------------------
  recorder:
    <<: *service
    profiles: ["sim", "real", "mixed"]
    command: ["swarm-recorder", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--output", "/opt/swarm/out/${SWARM_RUN_ID:-compose}.sqlite"]
  planner:
    <<: *service
    profiles: ["sim", "real", "mixed"]
    command: ["swarm-planner", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/planner.json"]
  optimizer:
    <<: *service
    profiles: ["sim", "real", "mixed"]
    command: ["swarm-optimizer", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/optimizer.json"]
  monitor:
    <<: *service
    profiles: ["sim", "real", "mixed"]
    command: ["swarm-monitor", "echo", "rt/swarm/swarm_state"]

  # --- sim: everything simulated ---------------------------------------------------------------
  localization-sim:
    <<: *service
    profiles: ["sim"]
    command: ["swarm-localization", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/localization.sim.json"]
  gateway-sim:
    <<: *service
    profiles: ["sim"]
    command: ["swarm-gateway", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/gateway.sim.json"]
  rssi-sim:
    <<: *service
    profiles: ["sim", "mixed"]
    command: ["swarm-rssi", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/rssi.sim.json"]

  # --- real and mixed: the lab's devices -------------------------------------------------------
  localization-vicon:
    <<: *service
    profiles: ["real", "mixed"]
    command: ["swarm-localization", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/localization.vicon.json"]
  gateway-xbee:
    <<: [*service, *devices]
    profiles: ["real", "mixed"]
    command: ["swarm-gateway", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/gateway.xbee.json"]
  rssi-xbee:
    <<: [*service, *devices]
    profiles: ["real"]
    command: ["swarm-rssi", "--run-id", "${SWARM_RUN_ID:-compose}",
              "--config", "/opt/swarm/deploy/compose/rssi.xbee.json"]
