#!/usr/bin/env python3
"""Installs a built granpipe into a scratch prefix and uses it as a user would.

check_install.py --build BUILD --source SOURCE --cxx CXX [--man 0|1] [--python DIR]

  - `cmake --install BUILD --prefix P` puts the binary, the libraries, the headers, the
    CMake package, the bash completion and (with --man 1) the man page under P;
  - tests/install/consumer, configured against P alone (find_package(granpipe)) and
    built, advances the paper's system 1000 steps through the installed libraries: its
    energies are those of the golden run (tests/perf/golden/default_energies.csv);
  - the installed completion completes the subcommands of `granpipe --help`, a
    subcommand's flags and the built-in scenarios;
  - with --python DIR (the module is built; DIR: where it installs under the prefix),
    `PYTHONPATH=P/DIR python3 -c "import granpipe; ..."` imports the installed package
    (not the build tree's) and advances the paper's system 1000 steps: the golden
    energies again.
Exits 1 with the problems listed, 0 when all is well.
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

STEPS = 1000
REL = 1e-9  # as tests/perf/golden_test.cpp


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        raise SystemExit(f"check_install: {' '.join(cmd)} failed ({r.returncode}):\n"
                         f"{r.stdout}{r.stderr}")
    return r.stdout


def golden_row(source, step):
    with open(os.path.join(source, "tests/perf/golden/default_energies.csv")) as f:
        for row in csv.DictReader(f):
            if int(row["step"]) == step:
                return row
    raise SystemExit(f"check_install: no step {step} in the golden energies")


def complete(script, words):
    """What the completion offers for the command line `words` (the last one being typed)."""
    quoted = " ".join("'" + w + "'" for w in words)
    text = (f"source '{script}'\nCOMP_WORDS=({quoted})\nCOMP_CWORD={len(words) - 1}\n"
            "_granpipe\nprintf '%s\\n' \"${COMPREPLY[@]}\"\n")
    return run(["bash", "-c", text]).split()


def help_subcommands(granpipe):
    """The subcommands `granpipe --help` lists."""
    text = run([granpipe, "--help"])
    block = text.split("Subcommands:", 1)[1]
    return [m.group(1) for m in re.finditer(r"^  (\S+)", block, re.M)]


PYTHON_CHECK = """
import sys, granpipe
sim = granpipe.Simulation(granpipe.scenario("poschel1992"))
sim.advance(int(sys.argv[1]))
e = sim.energies()
print(granpipe.__file__)
print(sim.n_grains, sim.step, repr(e["e_kin"]), repr(e["e_rot"]))
"""


def check_python(args, prefix, site, want, problems):
    """The installed module, imported from the prefix alone, steps as the golden run."""
    if not os.path.isfile(os.path.join(site, "granpipe", "__init__.py")):
        problems.append(f"not installed: the Python package under {site}")
        return
    env = dict(os.environ, PYTHONPATH=site)
    r = subprocess.run([sys.executable, "-c", PYTHON_CHECK, str(STEPS)], capture_output=True,
                       text=True, env=env, cwd=prefix)
    if r.returncode != 0:
        problems.append(f"PYTHONPATH={site} python3 -c 'import granpipe ...' failed:\n"
                        f"{r.stdout}{r.stderr}")
        return
    where, numbers = r.stdout.splitlines()
    if not where.startswith(site):
        problems.append(f"import granpipe found {where}, not the installed package in {site}")
    grains, step, e_kin, e_rot = numbers.split()
    if grains != "600" or step != str(STEPS):
        problems.append(f"python: not 600 grains at step {STEPS}: {numbers}")
    for got, key in [(e_kin, "kinetic_J"), (e_rot, "rotational_J")]:
        if not math.isclose(float(got), float(want[key]), rel_tol=REL):
            problems.append(f"python: {key} {got} at step {STEPS}, the golden run has "
                            f"{want[key]}")


def check(args, prefix, problems):
    run(["cmake", "--install", args.build, "--prefix", prefix])
    for rel in ["bin/granpipe", "lib/cmake/granpipe/granpipeConfig.cmake",
                "lib/cmake/granpipe/granpipeConfigVersion.cmake",
                "lib/cmake/granpipe/granpipeTargets.cmake",
                "include/granpipe/engine/simulation.hpp",
                "share/bash-completion/completions/granpipe"] + \
               (["share/man/man1/granpipe.1"] if args.man else []):
        if not os.path.isfile(os.path.join(prefix, rel)):
            problems.append(f"not installed: {rel}")
    if problems:
        return
    granpipe = os.path.join(prefix, "bin/granpipe")
    version = run([granpipe, "--version"]).splitlines()[0]
    if args.man:
        with open(os.path.join(prefix, "share/man/man1/granpipe.1")) as f:
            man = f.read()
        if not man.startswith(".\\\" DO NOT MODIFY") or version not in man or \
                ".TH GRANPIPE" not in man or "Subcommands" not in man:
            problems.append("granpipe.1 is not the man page of granpipe --help")

    # The consumer project, against the installed tree only.
    consumer = os.path.join(prefix, "consumer-build")
    env = dict(os.environ)
    env.pop("CMAKE_PREFIX_PATH", None)
    run(["cmake", "-S", os.path.join(args.source, "tests/install/consumer"), "-B", consumer,
         f"-DCMAKE_PREFIX_PATH={prefix}", f"-DCMAKE_CXX_COMPILER={args.cxx}",
         "-DCMAKE_BUILD_TYPE=Release"], env=env)
    run(["cmake", "--build", consumer, "-j2"], env=env)
    out = run([os.path.join(consumer, "consumer"), str(STEPS)])
    got = dict(line.split(" ", 1) for line in out.splitlines())
    want = golden_row(args.source, STEPS)
    if got.get("grains") != "600" or got.get("step") != str(STEPS):
        problems.append(f"consumer: not 600 grains at step {STEPS}:\n{out}")
    for key in ["kinetic_J", "rotational_J"]:
        g, w = float(got.get(key, "nan")), float(want[key])
        if not math.isclose(g, w, rel_tol=REL):
            problems.append(f"consumer: {key} {g!r} at step {STEPS}, the golden run has {w!r}")

    if args.python:
        check_python(args, prefix, os.path.join(prefix, args.python), want, problems)

    # The completion against the command line it completes.
    script = os.path.join(prefix, "share/bash-completion/completions/granpipe")
    subcommands = help_subcommands(granpipe)
    offered = complete(script, ["granpipe", ""])
    if sorted(offered) != sorted(subcommands):
        problems.append(f"completion offers {offered}, granpipe --help lists {subcommands}")
    for words, want_word in [(["granpipe", "ru"], "run"),
                             (["granpipe", "run", "--st"], "--steps"),
                             (["granpipe", "run", "poschel"], "poschel1992"),
                             (["granpipe", "stats", ""], "powerlaw"),
                             (["granpipe", "stats", "powerlaw", "--xm"], "--xmax")]:
        if want_word not in complete(script, words):
            problems.append(f"completion of {words} offers no {want_word}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--cxx", required=True)
    ap.add_argument("--man", type=int, default=1)
    ap.add_argument("--python", default="",
                    help="where the Python package installs under the prefix ('': not built)")
    args = ap.parse_args()
    prefix = tempfile.mkdtemp(prefix="granpipe-install-")
    problems = []
    try:
        check(args, prefix, problems)
    finally:
        shutil.rmtree(prefix, ignore_errors=True)
    for p in problems:
        print(f"check_install: {p}")
    if problems:
        return 1
    print("check_install: the installed tree builds a consumer and completes the CLI" +
          (", and imports as a Python module" if args.python else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
