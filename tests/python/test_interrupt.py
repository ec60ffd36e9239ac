"""Ctrl-C in advance(): KeyboardInterrupt at a step boundary, the state intact.

A helper thread sends SIGINT to the process while the main thread is in
advance(10**9). Where the signal lands does not decide the outcome: whatever step the
simulation stopped at, it must be fewer than asked for, and continuing from it must
give the bits of a simulation never interrupted. (The helper sleeps and signals while
advance() runs, so this also shows that advance() releases the GIL: otherwise the
helper could not run, and the test would hang until ctest's timeout.)
"""

import os
import signal
import threading
import time

import numpy as np
import pytest

from conftest import granpipe

REQUESTED = 10**9


def interrupt_advance(sim):
    """advance(REQUESTED) with a SIGINT from another thread; the KeyboardInterrupt."""
    go = threading.Event()

    def send():
        go.wait()
        time.sleep(0.3)
        os.kill(os.getpid(), signal.SIGINT)

    helper = threading.Thread(target=send)
    helper.start()
    try:
        go.set()
        sim.advance(REQUESTED)
    except KeyboardInterrupt as e:
        raised = e
    else:
        raised = None
    helper.join()
    return raised


def test_ctrl_c_stops_advance_at_a_step_boundary():
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        s = granpipe.scenario("poschel1992")
        sim = granpipe.Simulation(s, seed=4)
        # The signal may, on a loaded machine, land before advance() began: then nothing
        # ran, and the next attempt tells.
        for _ in range(10):
            assert interrupt_advance(sim) is not None, "no KeyboardInterrupt"
            if sim.step > 0:
                break
        stopped = sim.step
        assert 0 < stopped < REQUESTED
        sim.advance(300)  # the state goes on as if nothing happened
        reference = granpipe.Simulation(s, seed=4)
        reference.advance(stopped + 300)
        for a in ["positions", "velocities", "omega", "angle"]:
            assert np.array_equal(getattr(sim, a), getattr(reference, a)), a
        assert sim.energies() == reference.energies()
    finally:
        signal.signal(signal.SIGINT, previous)


def test_a_run_gives_ctrl_c_back_to_python(tmp_path):
    """granpipe.run installs the CLI's stop handlers only while it runs: afterwards a
    SIGINT is Python's KeyboardInterrupt again (were the CLI's handler left in place, the
    signal would only be recorded, and nothing raised)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        granpipe.run("poschel1992", out=tmp_path / "r", steps=100, figures=False,
                     analysis=False)
        with pytest.raises(KeyboardInterrupt):
            signal.raise_signal(signal.SIGINT)
            time.sleep(1)  # the handler runs at the next bytecode; never reached
    finally:
        signal.signal(signal.SIGINT, previous)


def test_ctrl_c_in_a_run_leaves_it_resumable(tmp_path):
    """A SIGINT at step 1000 of granpipe.run (raised by the run itself at that step:
    run/test_signal.hpp, so no timing): KeyboardInterrupt in Python, the directory a
    checkpoint without summary.json, and `granpipe run --resume` completes it with the
    bits of the run never stopped."""
    import subprocess
    import sys
    from conftest import cli
    out = tmp_path / "stopped"
    script = ("import granpipe\n"
              "try:\n"
              f"    granpipe.run('poschel1992', out={str(out)!r}, steps=3000, figures=False,\n"
              "                 analysis=False)\n"
              "except KeyboardInterrupt:\n"
              "    print('KeyboardInterrupt')\n")
    env = dict(os.environ, GRANPIPE_TEST_SIGNAL="INT@1000")
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env)
    assert r.returncode == 0 and r.stdout.strip() == "KeyboardInterrupt", r.stdout + r.stderr
    assert (out / "checkpoint.bin").is_file() and not (out / "summary.json").exists()
    assert granpipe.Simulation.restore(out / "checkpoint.bin").step == 1000
    cli("run", "--resume", out, "--quiet", "--no-figures", "--no-analysis")
    whole = tmp_path / "whole"
    cli("run", "poschel1992", "--steps", 3000, "--out", whole, "--quiet", "--no-figures",
        "--no-analysis")
    for name in ["final.csv", "energies.csv", "density.csv"]:
        assert (out / name).read_bytes() == (whole / name).read_bytes(), name
