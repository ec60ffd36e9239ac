"""granpipe from Python: the engine of the ``granpipe`` program, bound with pybind11.

A 2D discrete-element simulator of granular flow through narrow pipes (T. Pöschel,
J. Phys. I France 4, 499 (1994)). The same libraries as the CLI: the same scenario and
seed give the same bits here and in ``granpipe run``. See docs/python.md.

Scenarios
    scenario(name), load_scenario(path), scenarios(), Scenario: every key an attribute
    of its table (``s.grains.count = 300``), validated as the CLI's ``--set``.
Simulations
    Simulation(scenario, seed=None): advance(n) (Ctrl-C stops it at a step boundary),
    the particle arrays as numpy copies, energies(), density_field(), checkpoint() and
    Simulation.restore().
Runs
    run(scenario, out=...) makes an ordinary run directory; open_run(dir) reads one.
Statistics
    granpipe.stats: the power-law assessment of ``granpipe stats powerlaw`` and the
    spectra of a run's analysis.
Errors
    InputError (a ValueError: bad input, the CLI's message), EnvironmentError (an
    OSError: files, tools), BlowUpError (a RuntimeError: the simulation left physics);
    GranpipeWarning for physics warnings.
"""

from ._granpipe import (
    BlowUpError,
    EnvironmentError,
    GranpipeWarning,
    InputError,
    Scenario,
    ScenarioTable,
    Simulation,
    __version__,
    load_scenario,
    scenario,
    scenarios,
    version_text,
)
from . import stats
from .run_directory import Run, open_run
from .runner import run

__all__ = [
    "BlowUpError",
    "EnvironmentError",
    "GranpipeWarning",
    "InputError",
    "Run",
    "Scenario",
    "ScenarioTable",
    "Simulation",
    "__version__",
    "load_scenario",
    "open_run",
    "run",
    "scenario",
    "scenarios",
    "stats",
    "version_text",
]
