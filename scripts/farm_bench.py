#!/usr/bin/env python3
"""A farm of simulator processes on one machine, on loopback DDS (docs/benchmarks.md, "A farm").

Starts the evolution service and the gateway, then N simulator processes of one thread each, and
measures:
  - how long until the evolution service has seen all N (its log's "worker ... joined" lines);
  - an experiment of very short trials (so that dispatch, not physics, is the load): its
    evaluations per second, the share of the least-used worker (its evaluations over the mean),
    the evolution service's CPU time per evaluation and its peak memory, the simulators' memory;
  - the UDP datagrams the machine sent per evaluation while the experiment ran, and the share
    dropped for a full receive buffer (machine-wide counters of /proc/net/snmp);
  - the same experiment in one process (evogait-evolve, 2 threads): the dispatch overhead per
    evaluation is the difference of the two wall times per evaluation.
With --profile discovery-server every process is a client of a fast-discovery-server on
127.0.0.1 (config/dds/discovery-server.xml) instead of unicast discovery over loopback.

  scripts/farm_bench.py --bin build/bin [--workers 32] [--profile loopback|discovery-server]
                        [--evaluations 2000] [--duration 0.05] [--keep DIR]
Prints one markdown table row per run (--header prints the header first).
"""
import argparse
import fcntl
import json
import os
import random
import re
import signal
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def proc_stat(pid):
    """(user+system CPU seconds, peak resident MiB) of a live process."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    tick = os.sysconf("SC_CLK_TCK")
    cpu = (int(fields[11]) + int(fields[12])) / tick
    hwm = 0.0
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                hwm = int(line.split()[1]) / 1024.0
    return cpu, hwm


def udp_counters():
    """(datagrams sent, datagrams dropped for a full receive buffer) by this machine's UDP so far."""
    with open("/proc/net/snmp") as f:
        rows = [line.split() for line in f if line.startswith("Udp:")]
    named = dict(zip(rows[0][1:], rows[1][1:]))
    return int(named["OutDatagrams"]), int(named["RcvbufErrors"])


def config(evaluations, duration_s, seed):
    return {
        "name": "farm-bench", "algorithm": "random", "population_size": 50,
        "generations": max(1, evaluations // 50), "seed": seed, "initial": "stance",
        "trial": {"duration_s": duration_s, "settle_s": 0.0, "blend_s": 0.01},
    }


def stored(db, experiment_id):
    """(evaluations per second from the first to the last stored one, rows per worker)."""
    con = sqlite3.connect(db)
    rows = con.execute(
        "SELECT julianday(MIN(created_at)), julianday(MAX(created_at)), COUNT(*) FROM evaluations "
        "WHERE experiment_id = ?", (experiment_id,)).fetchone()
    per_worker = dict(con.execute(
        "SELECT worker, COUNT(*) FROM evaluations WHERE experiment_id = ? GROUP BY worker", (experiment_id,)))
    con.close()
    span_s = (rows[1] - rows[0]) * 86400.0
    return (rows[2] - 1) / span_s if span_s > 0 else 0.0, per_worker


def http(method, url, body=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, method=method, headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:
        return json.loads(r.read())


def wait_for(pred, timeout_s, step_s=0.02):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        v = pred()
        if v:
            return v
        time.sleep(step_s)
    return pred()


_domain_lock = None  # the open lock file: the lock lasts as long as this process


def lock_dds_domain():
    """A DDS domain of 1-100 for this run alone, as scripts/common.sh's lock_dds_domain picks it:
    the first of 100 down to 1 whose lock file (the tests' own, tests/test_domain.h) this process
    can lock. Above 101 DDS's ports fall into Linux's ephemeral range (32768-60999), where any
    process's outgoing socket can hold one first."""
    global _domain_lock
    for d in range(100, 0, -1):
        try:
            f = open("/tmp/evogait-test-dds-domain-%d.lock" % d, "a")
        except OSError:
            continue
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        _domain_lock = f
        return d
    return random.Random(os.getpid()).randint(1, 100)  # every domain locked


def run_farm(args, tmp):
    env = dict(os.environ)
    env["EVOGAIT_DDS_DOMAIN"] = os.environ.get("EVOGAIT_DDS_DOMAIN") or str(lock_dds_domain())
    with open(os.path.join(tmp, "domain.txt"), "w") as f:
        f.write(env["EVOGAIT_DDS_DOMAIN"] + "\n")
    procs = []
    if args.profile == "discovery-server":
        port = free_port()
        # The profile with this run's port in its <RemoteServer> locator (as docker/entrypoint.sh does).
        with open(os.path.join(ROOT, "config/dds/discovery-server.xml")) as f:
            xml = f.read().replace("<port>11811</port>", f"<port>{port}</port>")
        profile = os.path.join(tmp, "discovery-server.xml")
        with open(profile, "w") as f:
            f.write(xml)
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = profile
        procs.append(subprocess.Popen(["fast-discovery-server", "-i", "0", "-l", "127.0.0.1", "-p", str(port)],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env))
        time.sleep(0.5)
    else:
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = os.path.join(ROOT, "config/dds/loopback.xml")
    db = os.path.join(tmp, "farm.sqlite")
    evo_log = os.path.join(tmp, "evolution.log")
    try:
        evo = subprocess.Popen([os.path.join(args.bin, "evogait-evolution"), "--db", db, "--poll", "0.05"],
                               stdout=subprocess.DEVNULL, stderr=open(evo_log, "w"), env=env)
        procs.append(evo)
        gw_port = free_port()
        procs.append(subprocess.Popen([os.path.join(args.bin, "evogait-gateway"), "--db", db, "--port", str(gw_port)],
                                      stdout=subprocess.DEVNULL, stderr=open(os.path.join(tmp, "gateway.log"), "w"),
                                      env=env))
        base = f"http://127.0.0.1:{gw_port}/api/v1"

        def healthy():
            try:
                return http("GET", base + "/healthz")
            except OSError:
                return None
        if not wait_for(healthy, 30):
            raise SystemExit("farm_bench: the gateway did not start")
        time.sleep(1.0)  # the evolution service is up and has opened the database

        sim_log = open(os.path.join(tmp, "simulators.log"), "w")
        t0 = time.monotonic()
        sims = [subprocess.Popen([os.path.join(args.bin, "evogait-simulator"), "--threads", "1", "--id", f"farm-{i}"],
                                 stdout=subprocess.DEVNULL, stderr=sim_log, env=env) for i in range(args.workers)]
        procs.extend(sims)

        def all_seen():
            with open(evo_log) as f:
                counts = [int(m.group(1)) for m in re.finditer(r"\((\d+) live\)", f.read())]
            return counts and max(counts) >= args.workers
        seen = wait_for(all_seen, 120)
        seen_s = time.monotonic() - t0 if seen else float("nan")

        cpu0, _ = proc_stat(evo.pid)
        udp0 = udp_counters()
        exp = http("POST", base + "/experiments", config(args.evaluations, args.duration, 7))
        eid = exp["id"]

        def done():
            s = http("GET", f"{base}/experiments/{eid}")["status"]
            if s in ("failed", "cancelled"):
                raise SystemExit(f"farm_bench: the experiment {s}; logs in {tmp}")
            return s == "completed"
        if not wait_for(done, 1800, 0.2):
            raise SystemExit(f"farm_bench: the experiment did not finish; logs in {tmp}")
        cpu1, evo_mib = proc_stat(evo.pid)
        udp1 = udp_counters()
        sim_mib = sorted(proc_stat(p.pid)[1] for p in sims)
        rate, per_worker = stored(db, eid)
        n = sum(per_worker.values())
        counts = [per_worker.get(f"farm-{i}", 0) for i in range(args.workers)]
        return {
            "seen_s": seen_s, "rate": rate, "evaluations": n,
            "least_share": min(counts) / (n / args.workers) if n else 0.0,
            "workers_used": sum(1 for c in counts if c > 0),
            "evo_cpu_ms": 1000.0 * (cpu1 - cpu0) / n if n else 0.0,
            "evo_mib": evo_mib, "sim_mib": sim_mib[len(sim_mib) // 2],
            "datagrams": (udp1[0] - udp0[0]) / n if n else 0.0,
            "dropped": (udp1[1] - udp0[1]) / max(1, udp1[0] - udp0[0]),
        }
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGKILL)
        for p in procs:
            p.wait()


def run_local(args, tmp):
    path = os.path.join(tmp, "local.json")
    with open(path, "w") as f:
        json.dump(config(args.evaluations, args.duration, 7), f)
    db = os.path.join(tmp, "local.sqlite")
    subprocess.run([os.path.join(args.bin, "evogait-evolve"), "--config", path, "--db", db, "--threads", "2", "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    return stored(db, 1)[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build/bin"))
    ap.add_argument("--workers", type=int, default=32)
    ap.add_argument("--profile", choices=["loopback", "discovery-server"], default="loopback")
    ap.add_argument("--evaluations", type=int, default=2000)
    ap.add_argument("--duration", type=float, default=0.05)
    ap.add_argument("--header", action="store_true")
    ap.add_argument("--keep", metavar="DIR", help="write the logs and databases to DIR and keep them")
    args = ap.parse_args()
    for b in ("evogait-evolution", "evogait-gateway", "evogait-simulator", "evogait-evolve"):
        if not os.access(os.path.join(args.bin, b), os.X_OK):
            raise SystemExit(f"farm_bench: no {b} in {args.bin}; build first (scripts/test.sh builds everything)")
    if args.profile == "discovery-server" and not any(
            os.access(os.path.join(d, "fast-discovery-server"), os.X_OK) for d in os.environ.get("PATH", "").split(":")):
        raise SystemExit("farm_bench: fast-discovery-server is not on PATH (Debian package fastdds-tools)")
    if args.workers < 1 or args.evaluations < 50 or not 0.01 <= args.duration <= 600:
        raise SystemExit("farm_bench: --workers >= 1, --evaluations >= 50 and --duration in [0.01, 600] s")
    if args.header:
        print("| DDS discovery | workers | all seen after | eval/s (in one process, 2 threads) | least-used worker's share "
              "| dispatch overhead per evaluation | evolution service: CPU per evaluation, peak memory | simulator: peak memory "
              "| UDP datagrams per evaluation (dropped) |")
        print("|---|---|---|---|---|---|---|---|---|")
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        # A database left by an earlier run would be opened again and its experiment 1 read.
        for name in os.listdir(args.keep):
            if name.startswith(("farm.sqlite", "local.sqlite")):
                os.remove(os.path.join(args.keep, name))
        local, r = run_local(args, args.keep), run_farm(args, args.keep)
    else:
        with tempfile.TemporaryDirectory(prefix="evogait-farm-") as tmp:
            local, r = run_local(args, tmp), run_farm(args, tmp)
    overhead_ms = 1000.0 * (1.0 / r["rate"] - 1.0 / local) if r["rate"] > 0 and local > 0 else float("nan")
    print(f"| {args.profile} | {args.workers} | {r['seen_s']:.1f} s | {r['rate']:.0f} ({local:.0f}) | "
          f"{100 * r['least_share']:.0f} % ({r['workers_used']} of {args.workers} used) | {overhead_ms:.2f} ms | "
          f"{r['evo_cpu_ms']:.2f} ms, {r['evo_mib']:.0f} MiB | {r['sim_mib']:.0f} MiB | "
          f"{r['datagrams']:.0f} ({100 * r['dropped']:.1f} %) |")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
