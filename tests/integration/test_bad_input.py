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
    assert r.err == "--max-time soon: expected a duration from 1ps to 1000000s, such as 10ms, 2s, 500us\n"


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


@pytest.mark.parametrize("config, reason", [("configs", "is a directory"), ("/dev/zero", "not a regular file")])
def test_config_that_is_not_a_file(stereovp, config, reason):
    # /dev/zero never ends: read as a possible resolved config, it would fill memory.
    r = stereovp("run", config, firmware="hello", report=False, timeout=60)
    assert r.rc == 2
    assert r.err == f"{config}:1:1: error: cannot read file: {reason}\n"


def test_missing_firmware(stereovp):
    r = stereovp("run", DEFAULT, "--firmware", "nope.elf")
    assert r.rc == 2 and r.err == "nope.elf: cannot open: No such file or directory\n"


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
    (["--max-time", "soon"], "--max-time soon: expected a duration from 1ps to 1000000s, such as 10ms, 2s, 500us"),
    (["--quantum", "1parsec"],
     "--set cpu.quantum=1parsec:1:13: error: cpu.quantum: unknown unit 'parsec' for a time (use ps, ns, us, ms, s)"),
    (["--frobnicate"], "The following argument was not expected: --frobnicate"),
    (["--report", "/nonexistent/r.json"], "--report /nonexistent/r.json: cannot open for writing: /nonexistent is not a directory"),
    (["--trace", "/nonexistent/t.json"], "--trace /nonexistent/t.json: cannot open for writing: /nonexistent is not a directory"),
    (["--uart-out", "/nonexistent/u.txt"], "--uart-out /nonexistent/u.txt: cannot open for writing: /nonexistent is not a directory"),
])
def test_bad_flags(stereovp, flag, message):
    r = stereovp("run", DEFAULT, *flag, firmware="hello", report=False)
    assert r.rc == 2
    assert r.err.splitlines()[0] == message
    assert r.out == "", "nothing ran"


@pytest.mark.parametrize("firmware, message", [
    ("configs", "configs: is a directory"),
    ("/dev/zero", "/dev/zero: is not a regular file"),
])
def test_firmware_that_is_not_a_file(stereovp, firmware, message):
    r = stereovp("run", DEFAULT, "--firmware", firmware)
    assert r.rc == 2 and message in r.err


@pytest.mark.parametrize("value", ["1e7s", "0.4ps", "1e300s"])
def test_max_time_out_of_range(stereovp, value):
    r = stereovp("run", DEFAULT, "--max-time", value, firmware="hello")
    assert r.rc == 2
    assert f"--max-time {value}: expected a duration from 1ps to 1000000s" in r.err


@pytest.mark.parametrize("flag", ["--report", "--trace", "--uart-out", "--trace-mmio", "--trace-insn"])
def test_an_unwritable_output_fails_before_the_run(stereovp, flag):
    r = stereovp("run", DEFAULT, flag, "no/such/dir/out", firmware="hello", report=False)
    assert r.rc == 2
    assert f"{flag} no/such/dir/out: cannot open for writing: no/such/dir is not a directory" in r.err
    assert "Hello" not in r.out, "nothing ran"


def test_a_full_disk_loses_only_what_it_could_not_take(stereovp, tmp_path):
    trace = tmp_path / "trace.json"
    r = stereovp("run", DEFAULT, "--trace", trace, "--uart-out", "/dev/full", firmware="dma_loopback_irq")
    assert r.rc == 2
    assert "stereovp: UART output: write error (--uart-out or stdout)" in r.err
    assert "the run ended with exit (status 0), but 1 output(s) were not written" in r.err
    assert r.report["output_errors"] == ["UART output: write error (--uart-out or stdout)"]
    assert r.report["end"] == "exit" and trace.read_text().startswith("{")


def test_a_report_on_a_full_disk(stereovp, tmp_path):
    trace = tmp_path / "trace.json"
    r = stereovp("run", DEFAULT, "--report", "/dev/full", "--trace", trace, firmware="hello", report=False)
    assert r.rc == 2
    assert "--report /dev/full: write error: No space left on device" in r.err
    assert trace.read_text().startswith("{"), "the trace is still written"


def test_a_trace_on_a_full_disk_is_listed_in_the_report(stereovp):
    r = stereovp("run", DEFAULT, "--trace", "/dev/full", firmware="hello")
    assert r.rc == 2
    assert r.report["output_errors"] == ["--trace /dev/full: write error: No space left on device"]


@pytest.mark.parametrize("flag", ["--trace-mmio", "--trace-insn"])
def test_a_text_trace_on_a_full_disk_is_listed_in_the_report(stereovp, flag):
    # hello's UART writes are register accesses and instructions: both traces have lines to lose.
    r = stereovp("run", DEFAULT, flag, "/dev/full", firmware="hello")
    assert r.rc == 2
    assert r.report["end"] == "exit" and r.report["exit_status"] == 0
    assert r.report["output_errors"] == [f"{flag} /dev/full: write error: No space left on device"]


BAD = ROOT / "tests" / "configs" / "bad"


@pytest.mark.parametrize("name", ["nan_float", "negative_address", "address_64bit", "address_40bit", "not_utf8",
                                  "alias_bomb", "recursive_alias", "tag_bad_int", "stream_loop",
                                  "census_bits_mismatch"])
def test_bad_configs_reach_the_binary_with_their_location(stereovp, name):
    rel = f"tests/configs/bad/{name}.yaml"
    text = (BAD / f"{name}.yaml").read_bytes().decode("utf-8", errors="replace")
    expected = [f"{rel}:{line[len('# expect: '):]}" for line in text.splitlines() if line.startswith("# expect: ")]
    r = stereovp("run", rel, firmware="hello")
    assert r.rc == 2
    assert r.err.strip().splitlines()[-len(expected):] == expected


@pytest.mark.parametrize("args, message", [
    (["run", DEFAULT], "--firmware is required"),
    ([], "A subcommand is required"),
    (["eval", "--disparity", "x"], "eval: error: usage: eval --disparity D --gt G [--scale S] [--gt-scale S] "
                                   "[--invalid V]..."),
    (["eval", "--", "x"], "--: only `stereovp run` takes firmware arguments after --"),
    (["eval", "--events", "x"], "eval: error: usage: eval --events OUT (--gt-events RECORDING | --gt MAP "
                                "[--gt-scale S])"),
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
