#!/usr/bin/env bash
# The main job on embedded defaults: builds what is needed, runs a small evolution experiment
# into a local SQLite file, shows its progress, and prints where the results are.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

ensure_packages
build_project

out="$EVOGAIT_ROOT/demo-output"
mkdir -p "$out"
bin="$EVOGAIT_ROOT/build/bin"

log "one trial of the reference walking gait"
"$bin/evogait-sim" evaluate --genome "$EVOGAIT_ROOT/config/genomes/walking.json" \
  --record "$out/walking-trajectory.json" | tee "$out/walking-indicators.json"

log "results"
echo "indicators: $out/walking-indicators.json"
echo "trajectory (torso pose and joint angles at 50 Hz): $out/walking-trajectory.json"
