"""Shared fixtures: the repository, the command line of the same build, and its outputs."""

import csv
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("WMR_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
sys.path.insert(0, str(SOURCE_DIR / "examples"))

import wmr  # noqa: E402  (after the path to examples/)


@pytest.fixture(autouse=True)
def in_source_dir(monkeypatch):
    """Relative scenario paths mean the same to the module and the command line."""
    monkeypatch.chdir(SOURCE_DIR)


@pytest.fixture(scope="session")
def cli():
    """Runs the wmr program of this build; returns (exit code, stdout, stderr)."""
    binary = os.environ.get("WMR_BINARY")
    if not binary:
        pytest.skip("WMR_BINARY is not set (ctest sets it)")

    def run(*args):
        done = subprocess.run([binary, *map(str, args)], cwd=SOURCE_DIR, capture_output=True,
                              text=True, timeout=60, check=False)
        return done.returncode, done.stdout, done.stderr

    return run


def read_csv(path):
    """A CSV of numbers as {column: array}, each number parsed to the double it prints."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(row[j]) for row in body]) for j, name in enumerate(header)}


def physics_plants():
    return [p for p in ("bullet", "mujoco") if p in wmr.plants()]
