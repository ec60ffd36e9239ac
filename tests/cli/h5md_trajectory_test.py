#!/usr/bin/env python3
"""The H5MD trajectory of real runs, read with h5py (Debian's python3-h5py).

h5md_trajectory_test.py layout   the layout of H5MD 1.1; the last frame equals final.csv and
                                 the LAMMPS dump's frame of the same step, bit for bit
h5md_trajectory_test.py resume   a run killed (SIGKILL) after a checkpoint, resumed, stopped
                                 (SIGINT), resumed again has the uninterrupted run's file,
                                 dataset by dataset and byte for byte; a resume without the file, or with a
                                 damaged one, is refused (exit 2) and changes nothing

GRANPIPE_BIN names the granpipe to run (ctest sets it: the sanitizer build's in make asan).
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib

import h5py
import numpy as np

BIN = os.environ.get("GRANPIPE_BIN", "granpipe")
QUIET = ["-q", "--no-figures", "--no-analysis"]
# Short enough for the sanitizer build (some ten times slower than a release build).
STEPS, EVERY, CHECKPOINT = 1500, 250, 500

problems = []


def expect(ok, what):
    if not ok:
        problems.append(what)


def granpipe(args, cwd, signal=None):
    env = dict(os.environ)
    env.pop("GRANPIPE_TEST_SIGNAL", None)
    if signal:
        env["GRANPIPE_TEST_SIGNAL"] = signal
    r = subprocess.run([BIN, *args], cwd=cwd, env=env, capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def new_run(out, cwd, fmt, signal=None):
    return granpipe(["run", "--out", out, "--steps", str(STEPS),
                     "--set", f"output.trajectory_every={EVERY}",
                     "--set", f"output.trajectory_format={fmt}",
                     "--set", f"output.checkpoint_every={CHECKPOINT}", *QUIET], cwd, signal)


def checked(result, status, what):
    code, output = result
    if code != status:
        sys.exit(f"FAIL: {what}: exit {code}, expected {status}\n{output}")
    return output


def final_rows(run):
    with open(os.path.join(run, "final.csv")) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def last_dump_frame(path):
    """The last frame of a LAMMPS dump: step and rows by column name."""
    lines = open(path).read().split("\n")
    i, frame = 0, None
    while i < len(lines) and lines[i] == "ITEM: TIMESTEP":
        step, count = int(lines[i + 1]), int(lines[i + 3])
        columns = lines[i + 8].split()[2:]
        frame = step, [dict(zip(columns, row.split())) for row in lines[i + 9:i + 9 + count]]
        i += 9 + count
    return frame


def test_layout(tmp):
    checked(new_run("r", tmp, "all"), 0, "the run")
    run = os.path.join(tmp, "r")
    config = tomllib.load(open(os.path.join(run, "config.toml"), "rb"))
    length, width = config["pipe"]["length_m"], config["pipe"]["width_m"]
    dt = config["integration"]["dt_s"]
    rows = final_rows(run)
    grains = [r for r in rows if r["fixed"] == "0"]
    walls = [r for r in rows if r["fixed"] == "1"]
    n, frames = len(grains), STEPS // EVERY + 1

    with h5py.File(os.path.join(run, "trajectory", "trajectory.h5"), "r") as f:
        expect(list(f["h5md"].attrs["version"]) == [1, 1], "h5md version")
        expect(f["h5md/creator"].attrs["name"] == b"granpipe", "creator name")
        expect("version" in f["h5md/creator"].attrs, "creator version")
        expect("name" in f["h5md/author"].attrs, "author name")
        for group in ("grains", "walls"):
            box = f[f"particles/{group}/box"]
            expect(box.attrs["dimension"] == 2, f"{group} box dimension")
            expect(list(box.attrs["boundary"]) == [b"periodic", b"none"], f"{group} boundary")
            expect(list(box["edges"][()]) == [length, width], f"{group} edges")

        g = f["particles/grains"]
        for name, shape in (("position", (frames, n, 2)), ("velocity", (frames, n, 2)),
                            ("omega", (frames, n)), ("angle", (frames, n))):
            value = g[name]["value"]
            expect(value.shape == shape, f"{name} shape {value.shape}, expected {shape}")
            expect(value.maxshape == (None, *shape[1:]), f"{name} maxshape {value.maxshape}")
            expect(value.chunks is not None and value.chunks[0] == 1, f"{name} chunks")
            expect(list(g[name]["step"][()]) == list(range(0, STEPS + 1, EVERY)), f"{name} steps")
        time = g["position/time"][()]
        expect(np.array_equal(time, g["position/step"][()] * dt) or
               np.allclose(time, g["position/step"][()] * dt, rtol=1e-12, atol=0), "times")
        expect(list(g["id"][()]) == list(range(n)), "grain ids")
        expect(list(g["species"][()]) == [1] * n, "grain species")

        # The last frame is the final state: final.csv's rows, parsed to the same doubles.
        pos, vel = g["position/value"][-1], g["velocity/value"][-1]
        omega = g["omega/value"][-1]
        want = np.array([[float(r["x"]), float(r["y"])] for r in grains])
        expect(np.array_equal(pos, want), "last frame's positions == final.csv")
        want = np.array([[float(r["vx"]), float(r["vy"])] for r in grains])
        expect(np.array_equal(vel, want), "last frame's velocities == final.csv")
        expect(np.array_equal(omega, [float(r["omega"]) for r in grains]), "omega == final.csv")
        expect(np.array_equal(g["radius"][()], [float(r["radius"]) for r in grains]), "radii")

        w = f["particles/walls"]
        expect(isinstance(w["position"], h5py.Dataset) and w["position"].shape == (len(walls), 2),
               "walls stored once, as one time-independent dataset")
        expect(np.array_equal(w["position"][()],
                              [[float(r["x"]), float(r["y"])] for r in walls]), "walls == final.csv")
        expect(list(w["id"][()]) == list(range(n, n + len(walls))), "wall ids")

        # The LAMMPS dump's last frame, the same step: the same numbers.
        step, atoms = last_dump_frame(os.path.join(run, "trajectory", "trajectory.lammpstrj"))
        expect(step == g["position/step"][-1], "the dump's last frame is the same step")
        moving = sorted((a for a in atoms if a["type"] == "1"), key=lambda a: int(a["id"]))
        expect(np.array_equal(pos, [[float(a["x"]), float(a["y"])] for a in moving]),
               "positions == the dump's")
        expect(np.array_equal(g["angle/value"][-1], [float(a["angle"]) for a in moving]),
               "angles == the dump's")


def datasets(path):
    """Every dataset of a file: name -> (dtype, shape, bytes), and every attribute."""
    found = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            attrs = {k: np.asarray(v).tobytes() for k, v in obj.attrs.items()}
            if isinstance(obj, h5py.Dataset):
                found[name] = (obj.dtype.str, obj.shape, obj[()].tobytes(), attrs)
            else:
                found[name] = attrs
        f.visititems(visit)
    return found


def test_resume(tmp):
    checked(new_run("full", tmp, "h5md"), 0, "the uninterrupted run")
    # Killed at 1250, after the checkpoint of 1000: frames 1000 < step <= 1250 are dropped.
    checked(new_run("chain", tmp, "h5md", "KILL@1250"), -9, "the killed run")
    checked(granpipe(["run", "--resume", "chain", *QUIET], tmp, "INT@1100"), 130, "the stop")
    checked(granpipe(["run", "--resume", "chain", *QUIET], tmp), 0, "the last resume")
    full = datasets(os.path.join(tmp, "full", "trajectory", "trajectory.h5"))
    chain = datasets(os.path.join(tmp, "chain", "trajectory", "trajectory.h5"))
    expect(sorted(full) == sorted(chain), f"the same objects: {sorted(full)} vs {sorted(chain)}")
    for name in full:
        expect(full[name] == chain.get(name), f"{name} differs from the uninterrupted run's")
    h5 = ["trajectory", "trajectory.h5"]
    expect(open(os.path.join(tmp, "full", *h5), "rb").read() ==
           open(os.path.join(tmp, "chain", *h5), "rb").read(),
           "the resumed file is not the uninterrupted run's byte for byte")

    # Refused: no file, a damaged file. Nothing in the directory changes.
    checked(new_run("killed", tmp, "h5md", "KILL@750"), -9, "the killed run")
    killed = os.path.join(tmp, "killed")
    h5 = os.path.join(killed, "trajectory", "trajectory.h5")
    shutil.copy(h5, h5 + ".kept")
    for damage, message in ((lambda: os.remove(h5), "the file does not exist"),
                            (lambda: open(h5, "r+b").truncate(1000), "damaged")):
        damage()
        before = snapshot(killed)
        out = checked(granpipe(["run", "--resume", "killed", *QUIET], tmp), 2, message)
        expect("trajectory.h5: cannot resume the trajectory at step 500" in out and message in out,
               f"the refusal names the file and says '{message}': {out}")
        expect(snapshot(killed) == before, f"a refused resume ({message}) changed the directory")
        shutil.copy(h5 + ".kept", h5)
    os.remove(h5 + ".kept")
    checked(granpipe(["run", "--resume", "killed", *QUIET], tmp), 0, "the resume with its file")
    expect(datasets(h5) == full, "the resumed run's file == the uninterrupted run's")


def snapshot(directory):
    files = {}
    for root, _, names in os.walk(directory):
        for name in names:
            path = os.path.join(root, name)
            files[os.path.relpath(path, directory)] = open(path, "rb").read()
    return files


def main():
    mode = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="granpipe-h5md-") as tmp:
        {"layout": test_layout, "resume": test_resume}[mode](tmp)
    for p in problems:
        print("FAIL:", p)
    if problems:
        sys.exit(1)
    print(f"h5md_trajectory_test {mode}: ok")


if __name__ == "__main__":
    main()
