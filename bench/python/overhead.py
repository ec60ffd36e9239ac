#!/usr/bin/env python3
"""What stepping from Python costs, on the paper's run (not a test).

    bench/python/overhead.py [--build build] [--steps 200000] [--rounds 7]

Each round runs, in an order that rotates from round to round (so drifts of a shared
host's load fall on all three), each in a fresh process:
  c++     build/bench/granpipe_advance_bench N: the system of `granpipe run poschel1992`
          and one Simulation::advance(N), timed in the program (bench/python/advance.cpp)
  python  python3 -c: granpipe.Simulation(granpipe.scenario("poschel1992")).advance(N),
          the call timed in Python (the GIL released, the signal looks of every 333 steps)
  cli     granpipe run poschel1992 --steps N --out TMP --quiet --no-figures --no-analysis:
          summary.json's wall_time_s (its loop of advance() between the outputs due, with
          the samplers: window counts every 10 steps, energies every 100, ...)
and the whole process of each. Prints the medians and the ratios python / c++ (the
overhead of advance() from Python: the same work) and python / cli, with the per-round
ratios (docs/performance.md, "From Python"). All three must end in the same x of every
particle, bit for bit (the CLI's final.csv).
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
t, c = time.perf_counter(), time.process_time()
sim.advance(int(sys.argv[1]))
dt, dc = time.perf_counter() - t, time.process_time() - c
x = sim.positions[:, 0].tolist()
print(dt, dc)
print(",".join(repr(v) for v in x))
"""
# One core, as docs/performance.md times the paper's system (and as the CPU times need).
ENV = dict(os.environ, OMP_NUM_THREADS="1")


def run_cli(build, steps, scratch):
    out = os.path.join(scratch, f"cli-{time.monotonic_ns()}")
    t = time.perf_counter()
    subprocess.run([os.path.join(build, "granpipe"), "run", "poschel1992", "--steps",
                    str(steps), "--out", out, "--quiet", "--no-figures", "--no-analysis"],
                   check=True, stdout=subprocess.DEVNULL, env=ENV)
    process = time.perf_counter() - t
    with open(os.path.join(out, "summary.json")) as f:
        stepping = json.load(f)["wall_time_s"]
    with open(os.path.join(out, "final.csv")) as f:
        x = [float(r["x"]) for r in csv.DictReader(f)]
    return process, stepping, None, x


def run_cpp(build, steps):
    t = time.perf_counter()
    r = subprocess.run([os.path.join(build, "bench", "granpipe_advance_bench"), str(steps)],
                       check=True, capture_output=True, text=True, env=ENV)
    process = time.perf_counter() - t
    return (process, *parse_child(r.stdout))


def parse_child(stdout):
    """(wall s, CPU s, x) from the two lines a timed child prints."""
    lines = stdout.splitlines()
    wall, cpu = map(float, lines[0].split())
    return wall, cpu, [float(v) for v in lines[1].split(",")]


def run_python(build, steps):
    env = dict(ENV, PYTHONPATH=os.path.join(build, "python"))
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", CHILD, str(steps)], check=True, env=env,
                       capture_output=True, text=True)
    process = time.perf_counter() - t
    return (process, *parse_child(r.stdout))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--steps", type=int, default=200000)
    ap.add_argument("--rounds", type=int, default=7)
    args = ap.parse_args()
    who_all = ["c++", "python", "cli"]
    wall = {w: [] for w in who_all}
    cpu = {w: [] for w in who_all[:2]}
    process = {w: [] for w in who_all}
    with tempfile.TemporaryDirectory() as scratch:
        for r in range(args.rounds):
            order = who_all[r % 3:] + who_all[:r % 3]
            xs = {}
            for who in order:
                if who == "cli":
                    p, w, c, xs[who] = run_cli(args.build, args.steps, scratch)
                elif who == "c++":
                    p, w, c, xs[who] = run_cpp(args.build, args.steps)
                else:
                    p, w, c, xs[who] = run_python(args.build, args.steps)
                process[who].append(p)
                wall[who].append(w)
                if c is not None:
                    cpu[who].append(c)
            if not xs["cli"] == xs["python"] == xs["c++"]:
                raise SystemExit("overhead: the three did not end in the same state")
            print(f"round {r + 1}: " + ", ".join(
                f"{w} {wall[w][-1]:.3f} s" + (f" ({cpu[w][-1]:.3f} s CPU)" if w in cpu else "")
                for w in order), flush=True)
    med = statistics.median
    print(f"steps {args.steps}, rounds {args.rounds}, one thread, medians:")
    for w in who_all:
        print(f"  {w:7s} stepping {med(wall[w]):.3f} s wall ({args.steps / med(wall[w]):.4g} "
              "steps/s)" + (f", {med(cpu[w]):.3f} s CPU" if w in cpu else "") +
              f"; process {med(process[w]):.3f} s")

    def ratios(a, b):
        q = [x / y for x, y in zip(a, b)]
        return (f"{med(q):.4f} (median of the rounds' ratios; " +
                ", ".join(f"{v:.3f}" for v in q) + ")")

    print(f"  python / c++, CPU: {ratios(cpu['python'], cpu['c++'])}")
    print(f"  python / c++, wall: {ratios(wall['python'], wall['c++'])}")
    print(f"  python / cli, wall: {ratios(wall['python'], wall['cli'])}")

if __name__ == "__main__":
    main()
