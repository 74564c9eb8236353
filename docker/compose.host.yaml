# Host networking: for engines that cannot create bridge networks (e.g. dockerd started with
# --bridge=none), and for hosts whose simulators must be reached from other machines.
#
#   docker-compose -p evogait -f docker/compose.yaml -f docker/compose.host.yaml up -d
#
# Every container shares the host's network stack:
#   - the gateway listens directly on EVOGAIT_GATEWAY_ADDRESS:EVOGAIT_GATEWAY_PORT
#     [127.0.0.1:8080] (published ports do not apply);
#   - DDS uses /etc/evogait/dds/loopback.xml by default: everything on this machine, nothing
#     leaves it. For simulators on other machines set EVOGAIT_DDS_PROFILE to
#     /etc/evogait/dds/lan.xml (multicast) or discovery-server.xml with EVOGAIT_DISCOVERY_SERVER;
#   - pick an EVOGAIT_DDS_DOMAIN no other DDS application on the host uses.

services:
  gateway:
    network_mode: host
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: ${EVOGAIT_DDS_PROFILE:-/etc/evogait/dds/loopback.xml}
      EVOGAIT_BIND: ${EVOGAIT_GATEWAY_ADDRESS:-127.0.0.1}
      EVOGAIT_PORT: ${EVOGAIT_GATEWAY_PORT:-8080}

  evolution:
    network_mode: host
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: ${EVOGAIT_DDS_PROFILE:-/etc/evogait/dds/loopback.xml}

  simulator:
    network_mode: host
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: ${EVOGAIT_DDS_PROFILE:-/etc/evogait/dds/loopback.xml}

  discovery-server:
    network_mode: host
