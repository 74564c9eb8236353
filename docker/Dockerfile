# evogait container images. Build context: the repository root.
#
#   DOCKER_BUILDKIT=0 docker build --pull=never -f docker/Dockerfile --target gateway   -t evogait/gateway .
#   DOCKER_BUILDKIT=0 docker build --pull=never -f docker/Dockerfile --target evolution -t evogait/evolution .
#   DOCKER_BUILDKIT=0 docker build --pull=never -f docker/Dockerfile --target simulator -t evogait/simulator .
#   DOCKER_BUILDKIT=0 docker build --pull=never -f docker/Dockerfile --target discovery-server -t evogait/discovery-server .
#
# Stages:
#   builder           every build dependency, compiles the three services (Release, no tests)
#   runtime           debian:bookworm-slim + Fast DDS runtime, the entrypoint, the DDS profiles,
#                     the unprivileged user "evogait" (uid 10001) and /data
#   gateway           + cpp-httplib, Bullet, urdfdom; evogait-gateway; HEALTHCHECK GET /api/v1/healthz
#   evolution         evogait-evolution
#   simulator         + Bullet, urdfdom; evogait-simulator and the robot model
#   discovery-server  fast-discovery-server (Fast DDS discovery server)
#
# Only the source directories the build reads are copied into the builder, so editing docs,
# tests, scripts or docker/ does not invalidate the compile layer.

ARG DEBIAN_IMAGE=debian:bookworm-slim

# ---------------------------------------------------------------------------------------------
FROM ${DEBIAN_IMAGE} AS builder
ARG DEBIAN_FRONTEND=noninteractive
# The JRE (for fastddsgen) installs man-page alternatives: slim images lack /usr/share/man/man1.
RUN mkdir -p /usr/share/man/man1 \
 && apt-get update \
 && apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config \
      libfastrtps-dev fastddsgen fastdds-tools libfastcdr-dev default-jre-headless \
      libbullet-dev libeigen3-dev libsqlite3-dev sqlite3 libcpp-httplib-dev nlohmann-json3-dev \
      libgtest-dev libbenchmark-dev liburdfdom-dev liburdfdom-tools libcli11-dev libspdlog-dev \
      prometheus-cpp-dev \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /src
COPY CMakeLists.txt ./
COPY idl/ idl/
COPY db/ db/
COPY models/ models/
COPY config/ config/
COPY libs/ libs/
COPY services/ services/
# BUILD_JOBS: parallel compile jobs (default: every core).
ARG BUILD_JOBS=
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DEVOGAIT_BUILD_TESTS=OFF -DEVOGAIT_BUILD_BENCH=OFF \
 && cmake --build build -j"${BUILD_JOBS:-$(nproc)}" \
      --target evogait-gateway evogait-evolution evogait-simulator \
 && strip build/bin/evogait-gateway build/bin/evogait-evolution build/bin/evogait-simulator \
 && for b in gateway evolution simulator; do \
      printf 'evogait-%s needs: ' "$b"; \
      ldd "build/bin/evogait-$b" | awk '$3 ~ /^\// {print $3}' | xargs readlink -f \
        | sed 's|^/usr/lib/|/lib/|' | xargs dpkg -S 2>/dev/null | cut -d: -f1 | sort -u | tr '\n' ' '; \
      echo; \
    done

# ---------------------------------------------------------------------------------------------
FROM ${DEBIAN_IMAGE} AS runtime
ARG DEBIAN_FRONTEND=noninteractive
# libfastrtps2.9 brings libfastcdr1, libsqlite3-0, libssl3, libtinyxml2-9, libfoonathan-memory.
RUN apt-get update \
 && apt-get install -y --no-install-recommends libfastrtps2.9 libfastcdr1 libsqlite3-0 \
 && rm -rf /var/lib/apt/lists/* \
 && groupadd --system --gid 10001 evogait \
 && useradd --system --uid 10001 --gid evogait --home-dir /data --no-create-home \
      --shell /usr/sbin/nologin evogait \
 && install -d -o evogait -g evogait -m 0750 /data
COPY config/dds/ /etc/evogait/dds/
COPY docker/entrypoint.sh /usr/local/bin/evogait-entrypoint
COPY docker/healthcheck.sh /usr/local/bin/evogait-healthcheck
RUN chmod 0755 /usr/local/bin/evogait-entrypoint /usr/local/bin/evogait-healthcheck \
 && install -d -m 0755 /etc/evogait/dds/local
ENTRYPOINT ["evogait-entrypoint"]

# ---------------------------------------------------------------------------------------------
FROM runtime AS gateway
ARG DEBIAN_FRONTEND=noninteractive
# Bullet and urdfdom: the gateway can also run one-off trials in-process (--local-threads).
RUN apt-get update \
 && apt-get install -y --no-install-recommends libcpp-httplib0.11 libbullet3.24 liburdfdom-model3.0 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=builder /src/build/bin/evogait-gateway /usr/local/bin/
RUN if ldd /usr/local/bin/evogait-gateway | grep 'not found'; then exit 1; fi
ENV FASTRTPS_DEFAULT_PROFILES_FILE=/etc/evogait/dds/lan.xml \
    EVOGAIT_DDS_DOMAIN=0 \
    EVOGAIT_DB=/data/results.sqlite \
    EVOGAIT_BIND=0.0.0.0 \
    EVOGAIT_PORT=8080
USER evogait
WORKDIR /data
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=5s --start-period=10s --retries=3 CMD ["evogait-healthcheck", "gateway"]
CMD ["evogait-gateway"]

# ---------------------------------------------------------------------------------------------
FROM runtime AS evolution
COPY --from=builder /src/build/bin/evogait-evolution /usr/local/bin/
RUN if ldd /usr/local/bin/evogait-evolution | grep 'not found'; then exit 1; fi
ENV FASTRTPS_DEFAULT_PROFILES_FILE=/etc/evogait/dds/lan.xml \
    EVOGAIT_DDS_DOMAIN=0 \
    EVOGAIT_DB=/data/results.sqlite
USER evogait
WORKDIR /data
HEALTHCHECK --interval=10s --timeout=5s --start-period=10s --retries=3 CMD ["evogait-healthcheck", "process"]
CMD ["evogait-evolution"]

# ---------------------------------------------------------------------------------------------
FROM runtime AS simulator
ARG DEBIAN_FRONTEND=noninteractive
RUN apt-get update \
 && apt-get install -y --no-install-recommends libbullet3.24 liburdfdom-model3.0 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=builder /src/build/bin/evogait-simulator /usr/local/bin/
RUN if ldd /usr/local/bin/evogait-simulator | grep 'not found'; then exit 1; fi
COPY models/ /usr/share/evogait/models/
ENV FASTRTPS_DEFAULT_PROFILES_FILE=/etc/evogait/dds/lan.xml \
    EVOGAIT_DDS_DOMAIN=0 \
    EVOGAIT_MODEL=/usr/share/evogait/models/nao/nao_h25_v5.urdf
USER evogait
WORKDIR /tmp
HEALTHCHECK --interval=10s --timeout=5s --start-period=10s --retries=3 CMD ["evogait-healthcheck", "process"]
CMD ["evogait-simulator"]

# ---------------------------------------------------------------------------------------------
# The server takes its own options (-i, -l, -p), not the participant profile of the services.
FROM runtime AS discovery-server
COPY --from=builder /usr/bin/fast-discovery-server /usr/local/bin/
RUN if ldd /usr/local/bin/fast-discovery-server | grep 'not found'; then exit 1; fi
USER evogait
WORKDIR /tmp
EXPOSE 11811/udp
STOPSIGNAL SIGINT
HEALTHCHECK --interval=10s --timeout=5s --start-period=5s --retries=3 CMD ["evogait-healthcheck", "process"]
CMD ["fast-discovery-server", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
