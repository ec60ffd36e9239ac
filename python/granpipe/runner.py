"""granpipe.run: a run directory from Python, as ``granpipe run`` makes it."""

import os
import sys

from . import _granpipe
from .run_directory import open_run


def run(scenario, out, steps=None, figures=True, analysis=True, progress=False):
    """Runs ``scenario`` into the new directory ``out`` and returns it opened (a Run).

    The directory is an ordinary run directory (README, "Outputs"): run.json,
    config.toml, the tables, checkpoints, final.csv, figures/, analysis.json and
    summary.json, written by the same code as ``granpipe run SCENARIO --out OUT``, so
    ``granpipe plot``, ``granpipe analyze`` and ``granpipe run --resume OUT`` work on it.

    scenario  a Scenario, or a built-in name or TOML path as granpipe.scenario() takes.
    out       the run directory: must not exist, or be empty (InputError otherwise).
    steps     total steps (scenario.steps when None), as ``--steps``.
    figures   draw the figures at the end (and output.figures is true), as not
              ``--no-figures``.
    analysis  analyse the run at the end (analysis.json), as not ``--no-analysis``.
    progress  the CLI's progress display on stderr (off by default).

    summary.json's provenance.command_line is this process's: the interpreter and
    sys.argv. Ctrl-C stops the run as in the CLI (a checkpoint, resumable with
    ``granpipe run --resume OUT``) and raises KeyboardInterrupt. Bad input raises
    InputError and leaves no directory; a blow-up raises BlowUpError and keeps the
    directory with the outputs up to the last healthy state.
    """
    if not isinstance(scenario, _granpipe.Scenario):
        scenario = _granpipe.scenario(os.fspath(scenario))
    command_line = [sys.executable] + list(sys.argv)
    _granpipe._run(scenario, os.fspath(out), steps, bool(figures), bool(analysis),
                   bool(progress), command_line)
    return open_run(out)
