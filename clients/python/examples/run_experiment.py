#!/usr/bin/env python3
"""Submits an experiment, follows its progress on stderr, and prints its best evaluation's JSON
as the last line of stdout.

    python3 clients/python/examples/run_experiment.py --url http://127.0.0.1:8080 \
        --experiment config/experiments/demo.json [--token TOKEN]

Exit codes: 0 done, 1 the experiment failed or was cancelled, 2 the API refused the request
(its message on stderr), 3 the gateway cannot be reached.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from evogait_client import ApiError, Client  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", required=True, help="the gateway, e.g. http://127.0.0.1:8080")
    parser.add_argument("--experiment", required=True, help="experiment JSON file")
    parser.add_argument("--token", default=os.environ.get("EVOGAIT_API_TOKEN"), help="API token for POST")
    parser.add_argument("--poll", type=float, default=0.5, help="seconds between progress polls")
    args = parser.parse_args()
    with open(args.experiment) as f:
        config = json.load(f)
    api = Client(args.url, token=args.token)
    try:
        eid = api.submit_experiment(config)
        print("experiment %d submitted" % eid, file=sys.stderr)

        def progress(e):
            p = e["progress"]
            print("experiment %d: %s, %d of %d evaluations" % (eid, e["status"], p["evaluations_done"],
                                                                p["evaluations_total"]), file=sys.stderr)

        done = api.wait(eid, poll_s=args.poll, on_progress=progress)
        if done["status"] != "completed":
            print("experiment %d %s" % (eid, done["status"]), file=sys.stderr)
            return 1
        print(json.dumps(api.best(eid)))
        return 0
    except ApiError as e:
        print(str(e), file=sys.stderr)
        return 3 if e.status == 0 else 2


if __name__ == "__main__":
    sys.exit(main())
