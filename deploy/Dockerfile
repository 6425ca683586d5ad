# One image for every service: Debian 12, the project's own install script, the project built once.
# docker-compose.yml picks the service by its command.
FROM debian:12
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends ca-certificates sudo \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /opt/swarm
COPY . /opt/swarm
RUN deploy/scripts/install-deps.sh && SWARM_SHARED_DIR=/opt/swarm/shared deploy/scripts/build.sh \
    && rm -rf /var/lib/apt/lists/*
ENV PATH=/opt/swarm/build/bin:$PATH
# The loopback profile keeps DDS inside one host; compose runs on the host network with shared
# memory, so every container of one machine is on that host.
ENV FASTRTPS_DEFAULT_PROFILES_FILE=/opt/swarm/deploy/dds/loopback.xml
