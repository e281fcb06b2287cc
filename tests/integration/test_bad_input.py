"""Bad input to stereovp run: a clear message and exit status 2."""
import re

import pytest

DEFAULT = "configs/zu9eg.yaml"


def test_unknown_key_names_file_line_column(stereovp, tmp_path):
    cfg = tmp_path / "bad.yaml"
    cfg.write_text((open(DEFAULT).read()).replace("  cpi: 1.0", "  cpii: 1.0"))
    r = stereovp("run", cfg, firmware="hello")
    assert r.rc == 2
    assert f"{cfg}:" in r.err and "cpu.cpii: unknown key 'cpii' (did you mean 'cpi'?)" in r.err


def test_bad_override(stereovp):
    r = stereovp("run", DEFAULT, "--set", "cpu.frequency=fast", firmware="hello")
    assert r.rc == 2
    assert re.search(r"^--set cpu.frequency=fast:1:\d+: error: cpu.frequency: ", r.err, re.M), r.err
    assert "cpu.frequency" in r.err


def test_missing_config(stereovp):
    r = stereovp("run", "configs/nope.yaml", firmware="hello")
    assert r.rc == 2 and "configs/nope.yaml" in r.err


def test_not_an_elf(stereovp):
    r = stereovp("run", DEFAULT, "--firmware", "configs/zu9eg.yaml")
    assert r.rc == 2 and "configs/zu9eg.yaml: not an ELF file (bad magic)" in r.err


def test_wrong_machine(stereovp):
    r = stereovp("run", DEFAULT, "--firmware", "/bin/true")
    assert r.rc == 2 and "wrong machine 62 (expected EM_AARCH64 = 183)" in r.err


def test_segment_outside_ram(stereovp):
    # The same ELF on a config whose DDR is too small to hold it.
    r = stereovp("run", DEFAULT, "--set", "components.ddr.size=1MiB", firmware="hello")
    assert r.rc == 2
    assert "is outside RAM" in r.err


@pytest.mark.parametrize("flag", [["--max-time", "soon"], ["--frobnicate"]])
def test_bad_flags(stereovp, flag):
    r = stereovp("run", DEFAULT, *flag, firmware="hello")
    assert r.rc == 2
    assert r.err.strip()
