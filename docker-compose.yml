# One container per service, all from deploy/Dockerfile. Host networking and the host's /dev/shm,
# because Fast DDS discovers over UDP on the host and moves data through shared memory.
# Profiles: `sim` (simulated devices). Validate with: docker-compose config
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
  environment:
    SWARM_DOMAIN: "${SWARM_DOMAIN:-0}"
  restart: "no"

services:
  localization:
    <<: *service
    profiles: ["sim"]
    command: ["swarm-localization", "--config", "/opt/swarm/services/localization/localization.example.json"]
  recorder:
    <<: *service
    profiles: ["sim"]
    command: ["swarm-recorder", "--output", "/opt/swarm/out/compose-run.sqlite"]
