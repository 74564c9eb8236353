#!/usr/bin/env bash
# Builds everything and runs every test. Installs missing Debian packages first.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

EVOGAIT_PACKAGES+=(chromium)  # the dashboard's browser tests
ensure_packages
build_project

log "checking the robot model with check_urdf"
check_urdf "$EVOGAIT_ROOT/models/nao/nao_h25_v5.urdf" >/dev/null

log "running the tests"
cd "$EVOGAIT_BUILD"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 900

log "running the dashboard's browser tests (Chromium, playwright-core)"
"$EVOGAIT_ROOT/scripts/test-web.sh"
