"""python3 -m naobox SCENARIO: runs a fight and prints its report.json (no files written)."""

import argparse
import json
import sys

import naobox


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m naobox",
                                     description="Run a scenario (docs/scenarios.md) and print its report "
                                                 "(docs/report.md). Sweeps: python3 -m naobox.sweep --help.")
    parser.add_argument("scenario", help="a scenario file")
    parser.add_argument("--duration", type=float, metavar="S", help="override duration_s")
    args = parser.parse_args(argv)
    try:
        sc = naobox.load(args.scenario)
        if args.duration is not None:
            sc.duration_s = args.duration
    except naobox.InputError as e:
        print("naobox: " + str(e), file=sys.stderr)
        return 2
    text = naobox.run_json(sc)
    sys.stdout.write(text)
    return 0 if json.loads(text)["status"] == "ok" else 1


if __name__ == "__main__":
    sys.exit(main())
