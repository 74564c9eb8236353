#!/bin/bash
# HEALTHCHECK of the evogait images (no curl in the images).
#   evogait-healthcheck gateway   GET /api/v1/healthz on $EVOGAIT_PORT through bash's /dev/tcp;
#                                 healthy on HTTP 200 (503 means the database cannot be opened)
#   evogait-healthcheck process   the container's main process is alive
set -uo pipefail

case "${1:-process}" in
  gateway)
    host=${EVOGAIT_BIND:-0.0.0.0}
    case "$host" in 0.0.0.0 | "" | localhost) host=127.0.0.1 ;; esac
    port=${EVOGAIT_PORT:-8080}
    exec 3<>"/dev/tcp/$host/$port" || { echo "nothing listens on $host:$port"; exit 1; }
    printf 'GET /api/v1/healthz HTTP/1.1\r\nHost: %s\r\nConnection: close\r\n\r\n' "$host" >&3
    IFS= read -r -t 4 status <&3 || { echo "no answer from $host:$port"; exit 1; }
    exec 3<&-
    status=${status%$'\r'}
    case "$status" in
      "HTTP/1."?" 200"*) exit 0 ;;
      *) echo "GET /api/v1/healthz: $status"; exit 1 ;;
    esac
    ;;
  process)
    kill -0 1
    ;;
  *)
    echo "usage: evogait-healthcheck gateway|process" >&2
    exit 2
    ;;
esac
