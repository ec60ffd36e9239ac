#!/usr/bin/env python3
"""What stepping from Python costs against the CLI, on the paper's run (not a test).

    bench/python/overhead.py [--build build] [--steps 200000] [--rounds 7]

Each round runs, in alternating order (so drifts of a shared host's load fall on both):
  cli     granpipe run poschel1992 --steps N --out TMP --quiet --no-figures --no-analysis
  python  python3 -c: Simulation(granpipe.scenario("poschel1992")).advance(N)
each in a fresh process, and times
  process  the whole process (start, setup, steps, and for the CLI its outputs);
  stepping the CLI's summary.json wall_time_s (its loop of advance() between the outputs
           due, with the samplers), against the time of the one advance(N) call.
Prints the median of each and the ratios python / cli (docs/performance.md, "From
Python"). The Python advance(N) is checked to end in the CLI's final.csv, bit for bit.
"""

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

CHILD = r"""
import sys, time, granpipe
sim = granpipe.Simulation(granpipe.scenario("poschel1992"))
t = time.perf_counter()
sim.advance(int(sys.argv[1]))
dt = time.perf_counter() - t
x = sim.positions[:, 0].tolist()
print(dt)
print(",".join(repr(v) for v in x))
"""


def run_cli(build, steps, scratch):
    out = os.path.join(scratch, f"cli-{time.monotonic_ns()}")
    t = time.perf_counter()
    subprocess.run([os.path.join(build, "granpipe"), "run", "poschel1992", "--steps",
                    str(steps), "--out", out, "--quiet", "--no-figures", "--no-analysis"],
                   check=True, stdout=subprocess.DEVNULL)
    process = time.perf_counter() - t
    with open(os.path.join(out, "summary.json")) as f:
        stepping = json.load(f)["wall_time_s"]
    with open(os.path.join(out, "final.csv")) as f:
        x = [float(r["x"]) for r in csv.DictReader(f)]
    return process, stepping, x


def run_python(build, steps):
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", CHILD, str(steps)], check=True, env=env,
                       capture_output=True, text=True)
    process = time.perf_counter() - t
    lines = r.stdout.splitlines()
    return process, float(lines[0]), [float(v) for v in lines[1].split(",")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--steps", type=int, default=200000)
    ap.add_argument("--rounds", type=int, default=7)
    args = ap.parse_args()
    times = {"cli": ([], []), "python": ([], [])}
    with tempfile.TemporaryDirectory() as scratch:
        for r in range(args.rounds):
            order = ["cli", "python"] if r % 2 == 0 else ["python", "cli"]
            xs = {}
            for who in order:
                if who == "cli":
                    process, stepping, xs[who] = run_cli(args.build, args.steps, scratch)
                else:
                    process, stepping, xs[who] = run_python(args.build, args.steps)
                times[who][0].append(process)
                times[who][1].append(stepping)
            if xs["cli"] != xs["python"]:
                raise SystemExit("overhead: the Python state is not the CLI's final.csv")
            print(f"round {r + 1}: " + ", ".join(
                f"{w} {times[w][0][-1]:.3f} s ({times[w][1][-1]:.3f} s stepping)"
                for w in order), flush=True)
    med = {w: (statistics.median(p), statistics.median(s)) for w, (p, s) in times.items()}
    print(f"steps {args.steps}, rounds {args.rounds}, medians:")
    for w in ["cli", "python"]:
        print(f"  {w:7s} process {med[w][0]:.3f} s, stepping {med[w][1]:.3f} s "
              f"({args.steps / med[w][1]:.4g} steps/s)")
    print(f"  python / cli: process {med['python'][0] / med['cli'][0]:.4f}, "
          f"stepping {med['python'][1] / med['cli'][1]:.4f}")
    ratios = [p / c for p, c in zip(times["python"][1], times["cli"][1])]
    print(f"  per-round stepping ratios: " + ", ".join(f"{q:.4f}" for q in ratios))


if __name__ == "__main__":
    main()
