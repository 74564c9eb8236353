#!/usr/bin/env python3
"""How well a generation's trials fill W workers, replayed from a stored one-worker run.

A generation ends when its last trial does. Given the wall times of an experiment's trials, run
with one worker (`evogait-evolve --threads 1`, whose rows are stored in the order the trials
were dispatched), this replays each generation on W workers that each take the next trial when
they are free, in three orders:
  - dispatched: the order the runner handed them out (longest predicted first, after gen 0);
  - index: the individuals' order;
  - longest first: by their actual wall time (Graham's LPT rule: what a perfect prediction of
    the costs would give; not always the shortest schedule, but within 4/3 of it).
It prints the schedule's scaling for each: the one-worker time over the W-worker makespan.

  scripts/schedule_replay.py DB [DB ...] [--workers 2]
"""
import argparse
import heapq
import os
import sqlite3


def makespan(times, workers):
    free = [0.0] * workers
    for t in times:
        heapq.heappush(free, heapq.heappop(free) + t)
    return max(free)


def replay(path, workers):
    db = sqlite3.connect(path)
    out = []
    for (experiment,) in db.execute("SELECT id FROM experiments ORDER BY id"):
        total = 0.0
        spans = {"dispatched": 0.0, "index": 0.0, "longest first": 0.0}
        generations = [g for (g,) in db.execute(
            "SELECT DISTINCT generation FROM evaluations WHERE experiment_id = ? ORDER BY generation",
            (experiment,))]
        for g in generations:
            rows = db.execute(
                "SELECT id, individual, wall_time_s FROM evaluations "
                "WHERE experiment_id = ? AND generation = ? AND worker != 'cache'", (experiment, g)).fetchall()
            if not rows:
                continue
            total += sum(r[2] for r in rows)
            spans["dispatched"] += makespan([r[2] for r in sorted(rows)], workers)
            spans["index"] += makespan([r[2] for r in sorted(rows, key=lambda r: r[1])], workers)
            spans["longest first"] += makespan(sorted((r[2] for r in rows), reverse=True), workers)
        if total > 0:
            out.append((path, experiment, {k: total / v for k, v in spans.items()}))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("db", nargs="+")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    if a.workers < 1:
        ap.error("--workers must be at least 1")
    print("| %d workers: database | experiment | dispatched | index order | longest first by actual time |" % a.workers)
    print("|---|---|---|---|---|")
    results = [x for path in a.db for x in replay(path, a.workers)]
    for p, e, r in results:
        print("| %s | %d | %.3f | %.3f | %.3f |" % (os.path.basename(p), e, r["dispatched"], r["index"],
                                                  r["longest first"]))
    if len(results) > 1:
        mean = {k: sum(r[k] for _, _, r in results) / len(results) for k in ("dispatched", "index", "longest first")}
        print("| **mean** | | **%.3f** | **%.3f** | **%.3f** |" % (mean["dispatched"], mean["index"], mean["longest first"]))


if __name__ == "__main__":
    main()
