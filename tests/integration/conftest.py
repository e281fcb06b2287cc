"""Fixtures for running the stereovp binary on firmware from the sw/ build."""
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _path(var, default):
    return Path(os.environ.get(var, default))


BIN = _path("STEREOVP_BIN", ROOT / "build/platform/stereovp")
FIRMWARE = _path("STEREOVP_FIRMWARE_DIR", ROOT / "build/sw/apps")


class Run:
    def __init__(self, proc, report):
        self.rc = proc.returncode
        self.out = proc.stdout
        self.err = proc.stderr
        self.report = report


@pytest.fixture(scope="session")
def config_cache(tmp_path_factory):
    """The tests' resolved-config cache ($XDG_CACHE_HOME), not the user's."""
    return tmp_path_factory.mktemp("xdg-cache")


@pytest.fixture
def stereovp(tmp_path, config_cache):
    """stereovp('run', config, firmware=name, argv=[...], ...) -> Run with stdout, stderr, rc, report.

    argv: the firmware's arguments, passed after `--`; env: variables to set."""

    def run(*args, firmware=None, report=True, timeout=300, argv=None, env=None, cwd=ROOT):
        cmd = [str(BIN), *[str(a) for a in args]]
        if firmware:
            cmd += ["--firmware", str(FIRMWARE / f"{firmware}.elf")]
        report_path = tmp_path / "report.json"
        if report and args and args[0] == "run":
            cmd += ["--report", str(report_path)]
        if argv is not None:
            cmd += ["--", *[str(a) for a in argv]]
        environment = {**os.environ, "XDG_CACHE_HOME": str(config_cache), **(env or {})}
        proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=environment)
        data = json.loads(report_path.read_text()) if report_path.exists() else None
        return Run(proc, data)

    return run
