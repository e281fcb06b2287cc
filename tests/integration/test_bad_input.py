"""Bad input to stereovp: exit status 2 and the message that says what is wrong.

Each case asserts the message text, not just that stderr is non-empty (which
SystemC's banner used to satisfy on its own)."""
import json
import re
import subprocess
import sys

import pytest

from conftest import ROOT

DEFAULT = "configs/zu9eg.yaml"


def test_no_banner_on_stderr(stereovp):
    r = stereovp("run", DEFAULT, "--max-time", "soon", firmware="hello")
    assert r.rc == 2
    assert r.err == "--max-time soon: expected a duration such as 10ms, 2s, 500us\n"


def test_unknown_key_names_file_line_column(stereovp, tmp_path):
    cfg = tmp_path / "bad.yaml"
    cfg.write_text((open(DEFAULT).read()).replace("  cpi: 1.0", "  cpii: 1.0"))
    r = stereovp("run", cfg, firmware="hello")
    assert r.rc == 2
    assert r.err == f"{cfg}:11:3: error: cpu.cpii: unknown key 'cpii' (did you mean 'cpi'?)\n"


def test_bad_override(stereovp):
    r = stereovp("run", DEFAULT, "--set", "cpu.frequency=fast", firmware="hello")
    assert r.rc == 2
    assert r.err == ("--set cpu.frequency=fast:1:15: error: cpu.frequency: expected a frequency such as "
                     "'150MHz' or an integer in Hz, got 'fast'\n")


def test_missing_config(stereovp):
    r = stereovp("run", "configs/nope.yaml", firmware="hello")
    assert r.rc == 2
    assert r.err == "configs/nope.yaml:1:1: error: cannot read file: No such file or directory\n"


def test_missing_firmware(stereovp):
    r = stereovp("run", DEFAULT, "--firmware", "nope.elf")
    assert r.rc == 2 and r.err == "nope.elf: cannot open firmware file\n"


def test_not_an_elf(stereovp):
    r = stereovp("run", DEFAULT, "--firmware", "configs/zu9eg.yaml")
    assert r.rc == 2 and r.err == "configs/zu9eg.yaml: not an ELF file (bad magic)\n"


def test_wrong_machine(stereovp):
    r = stereovp("run", DEFAULT, "--firmware", "/bin/true")
    assert r.rc == 2 and "/bin/true: wrong machine 62 (expected EM_AARCH64 = 183)" in r.err


def test_segment_outside_ram(stereovp):
    # The same ELF on a config whose DDR (1 MiB, its buffers shrunk to fit) is too small to hold it.
    r = stereovp("run", DEFAULT, "--set", "components.ddr.size=1MiB", "--set", "buffers.src.size=4KiB",
                 "--set", "buffers.dst.size=4KiB", firmware="hello")
    assert r.rc == 2
    assert re.search(r"^stereovp: firmware segment \[0x100000, 0x[0-9a-f]+\) is outside RAM "
                     r"\(ddr\.mem is 0x0\.\.0xfffff\)", r.err, re.M), r.err
    assert r.report["end"] == "bad_input"


@pytest.mark.parametrize("flag, message", [
    (["--max-time", "soon"], "--max-time soon: expected a duration such as 10ms, 2s, 500us"),
    (["--quantum", "1parsec"],
     "--set cpu.quantum=1parsec:1:13: error: cpu.quantum: unknown unit 'parsec' for a time (use ps, ns, us, ms, s)"),
    (["--frobnicate"], "The following argument was not expected: --frobnicate"),
    (["--report", "/nonexistent/r.json"], "--report /nonexistent/r.json: cannot open the file for writing"),
    (["--trace", "/nonexistent/t.json"], "--trace /nonexistent/t.json: cannot open the file for writing"),
    (["--uart-out", "/nonexistent/u.txt"], "--uart-out /nonexistent/u.txt: cannot open the file for writing"),
])
def test_bad_flags(stereovp, flag, message):
    r = stereovp("run", DEFAULT, *flag, firmware="hello", report=False)
    assert r.rc == 2
    assert r.err.splitlines()[0] == message
    assert r.out == "", "nothing ran"


@pytest.mark.parametrize("args, message", [
    (["run", DEFAULT], "--firmware is required"),
    ([], "A subcommand is required"),
    (["eval", "--disparity", "x"], "eval: error: usage: eval --disparity D --gt G [--scale S] [--gt-scale S] "
                                   "[--invalid V]..."),
    (["eval", "--", "x"], "--: only `stereovp run` takes firmware arguments after --"),
])
def test_bad_command_lines(stereovp, args, message):
    r = stereovp(*args, report=False)
    assert r.rc == 2
    assert r.err.splitlines()[0] == message


def test_resolved_config_from_another_catalog_is_refused(stereovp, tmp_path):
    resolved = tmp_path / "resolved.json"
    text = subprocess.run([sys.executable, "-m", "gen.config", DEFAULT], cwd=ROOT, capture_output=True,
                          text=True, check=True).stdout
    config = json.loads(text)
    ours = config["_catalog_hash"]
    config["_catalog_hash"] = "0" * 64
    resolved.write_text(json.dumps(config))
    r = stereovp("run", resolved, firmware="hello", report=False)
    assert r.rc == 2
    assert r.err == (f"{resolved}: error: this resolved config was validated against block catalog {'0' * 64}, "
                     f"but this stereovp was built from catalog {ours}: rebuild stereovp (cmake --build build) "
                     "after changing gen/, or resolve the config again with this build's validator\n")
    r = stereovp("run", resolved, "--set", "cpu.cpi=2", firmware="hello", report=False)
    assert r.rc == 2
    assert r.err == f"--set cpu.cpi=2: {resolved} is a resolved config (JSON); put overrides on the YAML it came from\n"
