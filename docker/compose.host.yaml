# Host networking: for engines that cannot run containers on a bridge network (restricted
# sandboxes, engines without bridge support), and for machines whose containers must be reached
# by DDS from other machines.
#
#   docker-compose -p evogait -f docker/compose.yaml -f docker/compose.host.yaml up -d
#
# Every container shares the host's network stack:
#   - the gateway runs as the service "gateway-host" and listens directly on
#     EVOGAIT_GATEWAY_ADDRESS:EVOGAIT_GATEWAY_PORT [127.0.0.1:8080];
#   - DDS uses /etc/evogait/dds/loopback.xml by default: everything on this machine, nothing
#     leaves it. For simulators on other machines set EVOGAIT_DDS_PROFILE to
#     /etc/evogait/dds/lan.xml (multicast) or discovery-server.xml with EVOGAIT_DISCOVERY_SERVER;
#   - pick an EVOGAIT_DDS_DOMAIN no other DDS application on the host uses, in 0-101 (above it
#     the domain's ports fall into Linux's ephemeral port range).

services:
  # Compose refuses published ports together with host networking, and an override file cannot
  # remove the base file's ports: the bridge-networked gateway is parked in a profile that is
  # never started, and gateway-host takes its place.
  gateway:
    profiles: ["bridge-network-only"]

  gateway-host:
    image: ${EVOGAIT_IMAGE_PREFIX:-evogait}/gateway:${EVOGAIT_TAG:-latest}
    network_mode: host
    restart: unless-stopped
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: ${EVOGAIT_DDS_PROFILE:-/etc/evogait/dds/loopback.xml}
      EVOGAIT_DDS_DOMAIN: ${EVOGAIT_DDS_DOMAIN:-0}
      EVOGAIT_DISCOVERY_SERVER: ${EVOGAIT_DISCOVERY_SERVER:-}
      EVOGAIT_DB: /data/results.sqlite
      EVOGAIT_BIND: ${EVOGAIT_GATEWAY_ADDRESS:-127.0.0.1}
      EVOGAIT_PORT: ${EVOGAIT_GATEWAY_PORT:-8080}
      EVOGAIT_API_TOKEN: ${EVOGAIT_API_TOKEN:-}
    volumes:
      - data:/data
      - ./dds:/etc/evogait/dds/local:ro

  evolution:
    network_mode: host
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: ${EVOGAIT_DDS_PROFILE:-/etc/evogait/dds/loopback.xml}

  simulator:
    network_mode: host
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: ${EVOGAIT_DDS_PROFILE:-/etc/evogait/dds/loopback.xml}

  robot:
    network_mode: host
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: ${EVOGAIT_DDS_PROFILE:-/etc/evogait/dds/loopback.xml}

  discovery-server:
    network_mode: host
