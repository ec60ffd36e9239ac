"""granpipe.run makes the CLI's run directory; granpipe.open_run reads one."""

import json
import sys

import numpy as np
import pytest

from conftest import cli, granpipe, read_csv_exact

STEPS = 4000


@pytest.fixture(scope="module")
def python_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("py") / "run"
    s = granpipe.scenario("poschel1992")
    s.output.density_every = 200
    return s, granpipe.run(s, out=out, steps=STEPS, figures=False)


def test_run_directory_is_the_clis(python_run, tmp_path):
    s, run = python_run
    out = tmp_path / "cli"
    cli("run", "poschel1992", "--set", "output.density_every=200", "--steps", STEPS,
        "--out", out, "--quiet", "--no-figures")
    for name in ["energies.csv", "density.csv", "profile.csv", "windows.csv", "final.csv",
                 "config.toml"]:
        assert (out / name).read_bytes() == open(run.path(name), "rb").read(), name
    summary = run.summary
    assert summary["status"] == "complete" and summary["steps"] == STEPS
    assert summary["provenance"]["command_line"] == [sys.executable] + sys.argv
    assert summary["analysis"] == json.loads((out / "summary.json").read_text())["analysis"]
    assert run.config.scenario.steps == STEPS
    assert run.config.output.density_every == 200
    assert run.identity["seed"] == s.scenario.seed


def test_open_run_tables(python_run):
    _, run = python_run
    e = read_csv_exact(run.path("energies.csv"))
    frame = run.energies  # pandas
    assert hasattr(frame, "columns")
    assert list(frame.columns) == list(e)
    assert frame["e_kin"].tolist() == e["e_kin"]
    assert frame["step"].dtype == np.int64
    plain = granpipe.open_run(run.directory, use_pandas=False)
    arr = plain.energies
    assert isinstance(arr, np.ndarray) and arr.dtype.names == tuple(e)
    assert arr["e_kin"].tolist() == e["e_kin"] and arr["step"].tolist() == e["step"]
    final = plain.final
    assert final["x"].tolist() == read_csv_exact(run.path("final.csv"))["x"]
    t, phi = run.density_matrix()
    assert phi.shape == (STEPS // 200 + 1, len([c for c in run.density.columns
                                                if c.startswith("phi_")]))
    assert t.tolist() == run.density["time"].tolist()
    with open(run.path("analysis.json")) as f:
        assert run.analysis == json.load(f)
    assert run.snapshots == [0]  # 4000 steps: the next snapshot is due at 20,000
    snap = run.snapshot(0)
    assert list(snap.columns) == ["x", "y", "radius", "vx", "vy", "omega", "fixed", "angle"]


def test_run_refuses_a_used_directory_and_leaves_none_on_bad_input(python_run, tmp_path):
    _, run = python_run
    with pytest.raises(granpipe.InputError, match="exists and is not an empty directory"):
        granpipe.run("poschel1992", out=run.directory, steps=10)
    target = tmp_path / "never"
    with pytest.raises(granpipe.InputError, match="scenario.steps"):
        granpipe.run("poschel1992", out=target, steps=-5)
    assert not target.exists()
    with pytest.raises(granpipe.InputError, match="not a run directory"):
        granpipe.open_run(tmp_path)
