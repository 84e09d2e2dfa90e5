"""Shared fixtures: the glint CLI the module is compared with, and the source tree."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

SOURCE_DIR = Path(os.environ.get("GLINT_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def _cli_path():
    path = os.environ.get("GLINT_CLI")
    if not path:
        pytest.skip("GLINT_CLI is not set (ctest sets it to the built glint program)")
    return path


@pytest.fixture
def cli():
    """Runs `glint ARGS...`; returns the completed process (check=False)."""
    path = _cli_path()

    def run(*args, check=True):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=300)
        if check:
            assert done.returncode == 0, done.stderr
        return done

    return run


@pytest.fixture
def source_dir():
    return SOURCE_DIR


def read_npy(path):
    return np.load(path, allow_pickle=False)
