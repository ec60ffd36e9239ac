"""granpipe.Simulation: the bits of the CLI, arrays in identity order, checkpoints."""

import numpy as np
import pytest

from conftest import cli, granpipe, read_csv_exact

STEPS = 3000


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    """The CLI's run of the paper's scenario, seed 5, STEPS steps."""
    out = tmp_path_factory.mktemp("cli") / "run"
    cli("run", "poschel1992", "--seed", 5, "--steps", STEPS, "--out", out, "--quiet",
        "--no-figures", "--no-analysis")
    return out


def test_same_seed_gives_the_bits_of_the_cli(cli_run):
    sim = granpipe.Simulation(granpipe.scenario("poschel1992"), seed=5)
    sim.advance(STEPS)
    assert sim.step == STEPS and sim.time == STEPS * sim.dt
    final = read_csv_exact(cli_run / "final.csv")
    pos, vel = sim.positions, sim.velocities
    assert pos.shape == (sim.n_grains + sim.n_walls, 2)
    # Exact: the doubles of final.csv are read back bit for bit.
    assert pos[:, 0].tolist() == final["x"]
    assert pos[:, 1].tolist() == final["y"]
    assert vel[:, 0].tolist() == final["vx"]
    assert vel[:, 1].tolist() == final["vy"]
    assert sim.omega.tolist() == final["omega"]
    assert sim.radius.tolist() == final["radius"]
    assert sim.fixed.tolist() == [v == 1.0 for v in final["fixed"]]
    # The last row of energies.csv and density.csv, too.
    e = read_csv_exact(cli_run / "energies.csv")
    got = sim.energies()
    for k in ["step", "time", "e_kin", "e_rot", "e_kin_axial", "e_kin_transverse"]:
        assert got[k] == e[k][-1], k
    d = read_csv_exact(cli_run / "density.csv")
    phi = sim.density_field()
    assert phi.tolist() == [d[f"phi_{b}"][-1] for b in range(len(phi))]
    assert sim.centre_of_mass_x() == d["x_com"][-1]


def test_a_different_seed_gives_other_bits(cli_run):
    sim = granpipe.Simulation(granpipe.scenario("poschel1992"), seed=6)
    sim.advance(STEPS)
    assert sim.positions[:, 0].tolist() != read_csv_exact(cli_run / "final.csv")["x"]


def test_steps_in_pieces_give_the_bits_of_one_call():
    s = granpipe.scenario("poschel1992")
    one, pieces = granpipe.Simulation(s), granpipe.Simulation(s)
    one.advance(1000)
    for n in [1, 2, 97, 400, 500]:
        pieces.advance(n)
    assert pieces.step == 1000
    assert np.array_equal(one.positions, pieces.positions)
    assert np.array_equal(one.velocities, pieces.velocities)


def test_arrays_keep_identity_order_across_reorders(tmp_path):
    # Gaussian radii, so that each grain's radius names it; four slabs (about 1,000 grains
    # each, neighbor/slab_partition.hpp); and random axial speeds of up to 3 m/s, from an
    # initial-state file, so that grains cross between slabs and past the seam x = L,
    # which makes the engine reorder its store.
    s = granpipe.scenario("poschel1992-gauss")
    s.set({"grains.count": 4000, "pipe.length_m": 44.4})
    built = granpipe.Simulation(s, seed=3)
    pos, radius, fixed = built.positions, built.radius, built.fixed
    vx = np.where(fixed, 0.0, np.random.default_rng(1).uniform(-3.0, 3.0, len(radius)))
    state = tmp_path / "state.csv"
    with open(state, "w") as f:
        f.write("x,y,radius,vx,vy,omega,fixed\n")
        for k in range(len(radius)):
            f.write(f"{pos[k, 0]!r},{pos[k, 1]!r},{radius[k]!r},{vx[k]!r},0,0,{int(fixed[k])}\n")
    s.grains.initial_state = str(state)
    sim = granpipe.Simulation(s)
    n = sim.n_grains
    assert sim.radius.tolist() == radius.tolist()  # the file's rows, in its order
    store0 = sim._store_ids()
    ids = sim.id
    assert ids.tolist() == list(range(n + sim.n_walls))
    assert sim.fixed[:n].sum() == 0 and sim.fixed[n:].all()
    reordered = False
    length = s.pipe.length_m
    for _ in range(6):
        before = sim.positions
        sim.advance(500)
        reordered |= not np.array_equal(sim._store_ids(), store0)
        # The copies are in id order whatever the store's order: radii stay with their
        # rows, and no grain jumps between two reads (unless across the seam x = L).
        assert sim.radius.tolist() == radius.tolist()
        dx = np.abs(sim.positions[:n, 0] - before[:n, 0])
        assert np.all((dx < 0.01 * length) | (dx > 0.99 * length))
        assert np.array_equal(sim.id, ids)
    assert reordered, "the engine never reordered its grains: the test saw nothing"
    # A copy does not change when the simulation moves on.
    pos = sim.positions
    kept = pos.copy()
    sim.advance(10)
    assert np.array_equal(pos, kept) and not np.array_equal(sim.positions, kept)


def test_restored_checkpoint_continues_bit_for_bit(tmp_path):
    s = granpipe.scenario("poschel1992")
    s.contact.tangential_model = "spring_coulomb"  # a law with contact history, too
    for scenario in [granpipe.scenario("poschel1992"), s]:
        whole = granpipe.Simulation(scenario, seed=2)
        whole.advance(2000)
        half = granpipe.Simulation(scenario, seed=2)
        half.advance(1200)
        path = tmp_path / "state.bin"
        half.checkpoint(str(path))
        again = granpipe.Simulation.restore(str(path))
        assert again.step == 1200
        assert again.scenario == half.scenario
        again.advance(800)
        for a in ["positions", "velocities", "omega", "angle"]:
            assert np.array_equal(getattr(again, a), getattr(whole, a)), a
        assert again.energies() == whole.energies()


def test_restore_reads_a_run_directory_checkpoint(tmp_path, cli_run):
    sim = granpipe.Simulation.restore(str(cli_run / "checkpoint.bin"))
    assert sim.step == STEPS
    final = read_csv_exact(cli_run / "final.csv")
    assert sim.positions[:, 0].tolist() == final["x"]


def test_bad_input_raises_input_error(tmp_path):
    sim = granpipe.Simulation(granpipe.scenario("poschel1992"))
    with pytest.raises(granpipe.InputError, match="must be >= 0"):
        sim.advance(-1)
    with pytest.raises(granpipe.InputError, match="bins must be >= 1"):
        sim.density_field(0)
    bad = tmp_path / "bad.bin"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(granpipe.InputError, match="checkpoint"):
        granpipe.Simulation.restore(str(bad))
    sim.check()  # a healthy state passes the run's health checks
