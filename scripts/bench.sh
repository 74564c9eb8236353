#!/usr/bin/env bash
# Regenerates the tables of docs/benchmarks.md from commands in this repository, and prints
# the machine it ran on. Every table is rewritten in place between its markers
# (<!-- BEGIN bench:NAME --> ... <!-- END bench:NAME -->), with the machine and date; the commit
# each run measured is logged in docs/notes/performance-history.md ("Runs").
#   scripts/bench.sh                 trial throughput and speed, system throughput and scaling, a farm of
#                                    32 workers, gateway latency (~20 min)
#   scripts/bench.sh --learning      also the learning table (~30 min on 2 cores)
#   scripts/bench.sh --robustness    also the validation table, at the default physics and at the
#                                    converged reference (~20 min on 2 cores)
#   scripts/bench.sh --all           everything above
#   scripts/bench.sh --robustness-only  only the validation table
#   scripts/bench.sh --physics       only the before/after table of the physics in
#                                    docs/notes/physics-history.md (~15 min on 2 cores)
#   scripts/bench.sh --dashboard     only the dashboard's table in docs/dashboard.md (~3 min)
# Figures are ratios against a reference measured in the same run wherever a speed is given:
# machines here differ by 2.5x or more.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
EVOGAIT_PACKAGES+=(python3)

learning=0 robustness=0 physics=0 dashboard=0 only_robustness=0 sensitivity=0
for a in "$@"; do
  case "$a" in
    --learning) learning=1 ;;
    --robustness) robustness=1 ;;
    --robustness-only) robustness=1 only_robustness=1 ;;
    --all) learning=1 robustness=1 ;;
    --physics) physics=1 ;;
    --dashboard) dashboard=1 ;;
    --sensitivity) sensitivity=1 ;;
    *) echo "usage: scripts/bench.sh [--learning] [--robustness] [--all] | --robustness-only | --physics | --dashboard | --sensitivity" >&2; exit 2 ;;
  esac
done

ensure_packages
build_project

bin="$EVOGAIT_BUILD/bin"
out="$(mktemp -d /tmp/evogait-bench-XXXXXX)"
export FASTRTPS_DEFAULT_PROFILES_FILE="$EVOGAIT_ROOT/config/dds/loopback.xml"
use_or_lock_dds_domain

machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(date -u +%Y-%m-%d)"
commit="$(git -C "$EVOGAIT_ROOT" rev-parse --short HEAD)$(git -C "$EVOGAIT_ROOT" diff --quiet || echo '+changes')"
log "machine: $machine, commit $commit"
# The run's line in the notes' log: which commit the rewritten tables describe.
log_run() { printf -- '- %s: `scripts/bench.sh %s` on %s, commit %s\n' "$(date -u +%Y-%m-%d)" "$*" "$machine" "$commit" \
  >> "$EVOGAIT_ROOT/docs/notes/performance-history.md"; }
echo "$machine" > "$out/machine.txt"

# A pool of background jobs, $(nproc) at a time: `pool_run CMD... > FILE` starts one (waiting for a
# free slot first), `pool_wait` waits for all of them and fails if any failed.
pool_pids=()
pool_run() {
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do sleep 0.2; done
  "$@" &
  pool_pids+=($!)
}
pool_wait() {
  local failed=0 p
  for p in "${pool_pids[@]}"; do wait "$p" || failed=1; done
  pool_pids=()
  if [ "$failed" != 0 ]; then echo "bench.sh: a benchmark job failed (raw output in $out)" >&2; exit 1; fi
}

if [ "$dashboard" = 1 ]; then
  EVOGAIT_PACKAGES+=(chromium sqlite3)
  ensure_packages
  # Two real experiments (random search, 1 s trials): 100 evaluations, and 100 whose rows are
  # then repeated with SQL to 100,000 (and their generation rows to 1,000), as a long run leaves.
  db="$out/dashboard.sqlite"
  for n in small big; do
    printf '{"name": "%s", "algorithm": "random", "population_size": 100, "generations": 1, "seed": 5, "trial": {"duration_s": 1}}\n' "$n" > "$out/$n.json"
    "$bin/evogait-evolve" --config "$out/$n.json" --db "$db" --quiet >/dev/null
  done
  cols=$(sqlite3 "$db" "SELECT group_concat(name) FROM pragma_table_info('evaluations') WHERE name NOT IN ('id', 'experiment_id', 'generation')")
  gcols=$(sqlite3 "$db" "SELECT group_concat(name) FROM pragma_table_info('generations') WHERE name NOT IN ('experiment_id', 'generation')")
  sqlite3 "$db" "WITH RECURSIVE n(k) AS (SELECT 1 UNION ALL SELECT k + 1 FROM n WHERE k < 999)
    INSERT INTO evaluations (experiment_id, generation, $cols) SELECT experiment_id, generation + k, $cols FROM evaluations, n WHERE experiment_id = 2;
    WITH RECURSIVE n(k) AS (SELECT 1 UNION ALL SELECT k + 1 FROM n WHERE k < 999)
    INSERT INTO generations (experiment_id, generation, $gcols) SELECT experiment_id, generation + k, $gcols FROM generations, n WHERE experiment_id = 2;
    UPDATE experiments SET evaluations_total = 100000 WHERE id = 2;"
  log "experiment 2 holds $(sqlite3 "$db" 'SELECT COUNT(*) FROM evaluations WHERE experiment_id = 2') evaluations"
  port=$((19000 + RANDOM % 2000))
  "$bin/evogait-simulator" --threads 1 --id bench-web 2>"$out/simulator.log" & sim_pid=$!
  "$bin/evogait-gateway" --db "$db" --port "$port" 2>"$out/gateway.log" & gw_pid=$!
  trap 'kill $sim_pid $gw_pid 2>/dev/null || true' EXIT
  for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/api/v1/healthz" >/dev/null && break; sleep 0.1; done
  for _ in $(seq 150); do [ "$(curl -sf "http://127.0.0.1:$port/api/v1/workers" | jq '.workers | length')" -ge 1 ] && break; sleep 0.1; done
  best=$(curl -sf "http://127.0.0.1:$port/api/v1/experiments/1/best" | jq .id)
  (cd "$EVOGAIT_ROOT/web" && node bench/dashboard.bench.mjs --base "http://127.0.0.1:$port" --big 2 --small 1 --evaluation "$best") > "$out/dashboard.md"
  cat "$out/dashboard.md"
  python3 - "$EVOGAIT_ROOT/docs/dashboard.md" "$out/dashboard.md" "$machine" <<'PY'
import re, sys
doc, table, machine = sys.argv[1], open(sys.argv[2]).read().strip(), sys.argv[3]
text = open(doc).read()
block = f"<!-- BEGIN bench:dashboard -->\nMeasured on {machine} (`scripts/bench.sh --dashboard`).\n\n{table}\n<!-- END bench:dashboard -->"
text = re.sub(r"<!-- BEGIN bench:dashboard -->.*?<!-- END bench:dashboard -->", lambda m: block, text, flags=re.S)
open(doc, "w").write(text)
PY
  log "dashboard table rewritten in docs/dashboard.md (raw output in $out)"
  log_run --dashboard
  exit 0
fi

if [ "$sensitivity" = 1 ]; then
  # config/genomes/champion.json and the best open-loop gait on the nao-dc servo, each setting
  # held at one value while the conditions draw the rest (10 conditions of seed 3000), in both
  # engines: delay 0-40 ms, the motor board's gain x 0.5 / 1 / 1.5, backlash 0 / 1 / 2 degrees.
  log "sensitivity (evogait-sim validate --conditions 10 --seed 3000 on nao-dc, $(nproc) at a time)"
  python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
settings = [("delay_ms", v, {"servo": {"model": "nao-dc", "transport_delay_s": v / 1000}},
             {"actuator": {"transport_delay_s_min": v / 1000, "transport_delay_s_max": v / 1000}}) for v in (0, 10, 20, 30, 40)]
settings += [("gain_x", v, {"servo": {"model": "nao-dc", "transport_delay_s": 0.01, "board_gain_per_rad": 8.0 * v}},
              {"servo_gain_spread": 0.0}) for v in (0.5, 1.0, 1.5)]
settings += [("backlash_deg", v, {"servo": {"model": "nao-dc", "transport_delay_s": 0.01, "backlash_deg": v}},
              {"actuator": {"backlash_deg_min": v, "backlash_deg_max": v}}) for v in (0, 1, 2)]
for name, v, options, ranges in settings:
    json.dump(options, open(os.path.join(out, f"sens-{name}-{v}.options.json"), "w"))
    json.dump(ranges, open(os.path.join(out, f"sens-{name}-{v}.ranges.json"), "w"))
PY
  for g in champion transfer-response; do
    for f in "$out"/sens-*.options.json; do
      s=$(basename "$f" .options.json)
      for engine in bullet mujoco; do
        pool_run "$bin/evogait-sim" validate --genome "$EVOGAIT_ROOT/config/genomes/$g.json" --options "$f" \
          --ranges "$out/$s.ranges.json" --engine "$engine" --conditions 10 --seed 3000 > "$out/$s.$g.$engine.json"
      done
    done
  done
  pool_wait
  python3 - "$out" "$EVOGAIT_ROOT/docs/benchmarks.md" "$machine" <<'PY'
import glob, json, os, re, sys
out, doc, machine = sys.argv[1:4]
rows = {}
for f in glob.glob(os.path.join(out, "sens-*.json")):
    m = re.match(r"^sens-(\w+)-([\d.]+)\.([\w-]+)\.(bullet|mujoco)\.json$", os.path.basename(f))
    if not m:
        continue  # the options and ranges files
    name, value, gait, engine = m.groups()
    r = json.load(open(f))
    rows.setdefault((gait, name, float(value)), {})[engine] = r
label = {"delay_ms": "delay {:g} ms", "gain_x": "board gain x {:g}", "backlash_deg": "backlash {:g} deg"}
order = {"delay_ms": 0, "gain_x": 1, "backlash_deg": 2}
lines = ["| gait | setting | Bullet survival | Bullet speed, m/s | Bullet drift / distance | MuJoCo survival | MuJoCo speed, m/s | MuJoCo drift / distance |",
         "|---|---|---|---|---|---|---|---|"]
for (gait, name, value) in sorted(rows, key=lambda k: (k[0] != "champion", order[k[1]], k[2])):
    cells = []
    for engine in ("bullet", "mujoco"):
        r = rows[(gait, name, value)][engine]
        cells += [f"{100 * r['survival_rate']:.0f} %", f"{r['speed_mps']['median']:.3f}",
                  f"{100 * r['lateral_deviation_per_distance']['median']:.1f} %"]
    lines.append(f"| `{gait}.json` | {label[name].format(value)} | " + " | ".join(cells) + " |")
block = ("<!-- BEGIN bench:sensitivity -->\nMeasured on " + machine + " with `scripts/bench.sh --sensitivity` "
         "(each cell: `evogait-sim validate --conditions 10 --seed 3000` on the nao-dc servo, the setting held, the rest drawn; "
         "speed is the median with a fall counted as 0).\n\n" + "\n".join(lines) + "\n<!-- END bench:sensitivity -->")
text = open(doc).read()
if "<!-- BEGIN bench:sensitivity -->" in text:
    text = re.sub(r"<!-- BEGIN bench:sensitivity -->.*?<!-- END bench:sensitivity -->", lambda m: block, text, flags=re.S)
else:
    text = text.rstrip() + "\n\n## Sensitivity to the actuator (nao-dc)\n\n" + block + "\n"
open(doc, "w").write(text)
PY
  log_run --sensitivity
  log "sensitivity table rewritten in docs/benchmarks.md (raw output in $out)"
  exit 0
fi

if [ "$physics" = 1 ]; then
  # Each committed gait under 50 unseen conditions, with the physics changes switched on one by
  # one (config/physics/*.json), and the last stage in MuJoCo too.
  log "physics before/after (evogait-sim validate --conditions 50 --seed 1000, $(nproc) at a time)"
  runs=()
  for g in fast-shuffle robust walking; do
    for stage in before motors motors-stops collisions honest; do
      runs+=("$g $stage bullet")
    done
    runs+=("$g honest mujoco")
  done
  while read -r g stage engine; do
    pool_run "$bin/evogait-sim" validate --genome "$EVOGAIT_ROOT/config/genomes/$g.json" \
      --options "$EVOGAIT_ROOT/config/physics/$stage.json" --engine "$engine" --conditions 50 --seed 1000 \
      > "$out/physics-$g-$stage-$engine.json"
  done < <(printf '%s\n' "${runs[@]}")
  pool_wait
  python3 "$EVOGAIT_ROOT/scripts/bench_tables.py" "$out" "$EVOGAIT_ROOT/docs/notes/physics-history.md"
  log_run --physics
  log "physics table rewritten in docs/notes/physics-history.md (raw output in $out)"
  exit 0
fi

if [ "$only_robustness" = 0 ]; then
  log "trial throughput (trial_bench, 5 repetitions, interleaved)"
  "$bin/trial_bench" --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
    --benchmark_format=json --benchmark_min_time=1 > "$out/trial.json"

  log "trial speed against MuJoCo and the 0.5 ms reference (speed_bench)"
  "$bin/speed_bench" --rounds 5 --seeds 4 > "$out/speed.md"
  echo "CPU: $machine"
  cat "$out/speed.md"

  log "whole system, GA scaling and gateway latency (system_bench)"
  "$bin/system_bench" --evaluations 200 --ga-generations 10 --ga-repetitions 5 --gateway-rows 100000 --requests 300 > "$out/system.md"

  log "dispatch order replayed on 2 and 4 workers (evogait-evolve --threads 1, seeds 5-8; schedule_replay.py)"
  dbs=()
  for seed in 5 6 7 8; do
    printf '{"name": "schedule-%s", "algorithm": "ga", "population_size": 20, "generations": 10, "seed": %s, "initial": "stance"}\n' \
      "$seed" "$seed" > "$out/schedule-$seed.json"
    rm -f "$out/schedule-$seed.sqlite"
    "$bin/evogait-evolve" --config "$out/schedule-$seed.json" --db "$out/schedule-$seed.sqlite" --threads 1 --quiet > /dev/null
    dbs+=("$out/schedule-$seed.sqlite")
  done
  {
    python3 "$EVOGAIT_ROOT/scripts/schedule_replay.py" --workers 2 "${dbs[@]}"
    echo
    python3 "$EVOGAIT_ROOT/scripts/schedule_replay.py" --workers 4 "${dbs[@]}"
  } > "$out/schedule.md"

  log "a farm of 32 simulator processes (farm_bench.py, loopback and discovery server), one SQLite writer (store_bench)"
  {
    # The services' logs and databases stay in the raw output (a slow run can be read afterwards).
    python3 "$EVOGAIT_ROOT/scripts/farm_bench.py" --bin "$bin" --header --workers 32 --evaluations 2000 \
      --keep "$out/farm-loopback"
    python3 "$EVOGAIT_ROOT/scripts/farm_bench.py" --bin "$bin" --workers 32 --evaluations 2000 --profile discovery-server \
      --keep "$out/farm-discovery-server"
    echo
    echo "| writer | evaluations | rate |"
    echo "|---|---|---|"
    "$bin/store_bench" --rows 20000
  } > "$out/farm.md"
fi

if [ "$learning" = 1 ]; then
  log "learning (learning_bench --budgets 500,2000 --seeds 3)"
  "$bin/learning_bench" --budgets 500,2000 --seeds 3 > "$out/learning.md" 2>"$out/learning.log"
fi

if [ "$robustness" = 1 ]; then
  log "robustness (evogait-sim validate --conditions 50 --seed 1000, and at the reference physics, $(nproc) at a time)"
  for g in fast-shuffle robust walking transfer transfer-fast transfer-explicit transfer-response cmaes-stepping; do
    pool_run "$bin/evogait-sim" validate --genome "$EVOGAIT_ROOT/config/genomes/$g.json" --conditions 50 \
      --seed 1000 > "$out/validate-$g.json"
    pool_run "$bin/evogait-sim" validate --genome "$EVOGAIT_ROOT/config/genomes/$g.json" --conditions 50 \
      --seed 1000 --ranges "$EVOGAIT_ROOT/config/ranges/reference.json" > "$out/validate-$g-reference.json"
  done
  pool_wait
fi

python3 "$EVOGAIT_ROOT/scripts/bench_tables.py" "$out" "$EVOGAIT_ROOT/docs/benchmarks.md"
log_run "$@"
log "tables rewritten in docs/benchmarks.md (raw output in $out)"
