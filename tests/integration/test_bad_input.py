"""Bad input to stereovp run: a clear message and exit status 2."""
import re

import pytest

from conftest import ROOT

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


@pytest.mark.parametrize("flag", ["--report", "--trace", "--uart-out"])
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
