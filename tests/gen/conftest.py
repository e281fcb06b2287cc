"""Shared helpers for the generator tests (run from the repository root)."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)


def run(*args, cwd=ROOT):
    """Run a module of this repo with Debian's python (jinja2/yaml live there)."""
    return subprocess.run([sys.executable, *args], cwd=cwd, capture_output=True, text=True)


@pytest.fixture(scope="session")
def catalog():
    from gen import catalog as cat
    return cat.load()
