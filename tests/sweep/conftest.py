"""Fixtures for the sweep and plot tests: the stereovp binary, the firmware, specs in tmp."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
BIN = Path(os.environ.get("STEREOVP_BIN", ROOT / "build/platform/stereovp"))
FIRMWARE = Path(os.environ.get("STEREOVP_FIRMWARE_DIR", ROOT / "build/sw/apps"))
CENSUS = ROOT / "configs/census_640x480.yaml"
CENSUS_ELF = FIRMWARE / "census_stereo.elf"


def fill(text):
    """A spec template with {base} and {firmware} filled in."""
    return text.replace("{base}", str(CENSUS)).replace("{firmware}", str(CENSUS_ELF))


def stereovp(*args, timeout=600, env=None):
    """The binary (which hands `sweep` and `plot` over to gen.sweep)."""
    return subprocess.run([str(BIN), *[str(a) for a in args]], capture_output=True, text=True,
                          timeout=timeout, env={**os.environ, **(env or {})}, stdin=subprocess.DEVNULL)


@pytest.fixture
def spec_file(tmp_path):
    def write(text, name="spec.yaml"):
        path = tmp_path / name
        path.write_text(fill(text))
        return path
    return write
