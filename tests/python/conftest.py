"""Shared by the tests of the Python module: the CLI beside it, and how to read its files.

ctest runs each file with PYTHONPATH=<build>/python, GRANPIPE_BIN=<build>/granpipe and
GRANPIPE_SOURCE (tests/python/CMakeLists.txt); without the module they skip.
"""

import csv
import os
import subprocess

import pytest

granpipe = pytest.importorskip("granpipe", reason="the Python module is not built "
                                                 "(GRANPIPE_BUILD_PYTHON=OFF)")

GRANPIPE_BIN = os.environ.get("GRANPIPE_BIN", "granpipe")
SOURCE = os.environ.get("GRANPIPE_SOURCE",
                        os.path.dirname(os.path.dirname(os.path.dirname(__file__))))


def cli(*args, check=True):
    """Runs the granpipe program; returns the CompletedProcess (text)."""
    r = subprocess.run([GRANPIPE_BIN, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"granpipe {' '.join(map(str, args))}: exit {r.returncode}\n"
                             f"{r.stdout}{r.stderr}")
    return r


def cli_error(*args):
    """The one-line message the CLI prints for bad input (exit 2), without its prefix."""
    r = cli(*args, check=False)
    assert r.returncode == 2, r.stderr
    line = r.stderr.strip().splitlines()[-1]
    prefix = "granpipe: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


def read_csv_exact(path):
    """A CSV of granpipe as a dict of columns of Python floats (float() of the shortest
    round-trip text: the exact doubles written)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}
