"""stereovp batch (the sweep's runner): runs forked from one process give what
separate `stereovp run` processes give, and a bad request or a dead server
leaves nothing behind."""
import json
import os
import subprocess
import time

from conftest import BIN, FIRMWARE, ROOT
from test_timing_only import without_wall_time

CENSUS = "configs/census_640x480.yaml"


def request(argv, tmp_path, name):
    return {"argv": argv, "stdout": str(tmp_path / f"{name}.out"), "stderr": str(tmp_path / f"{name}.err")}


def serve(requests, timeout=300):
    lines = "".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in requests)
    proc = subprocess.run([str(BIN), "batch"], input=lines, capture_output=True, text=True, timeout=timeout, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    return [json.loads(line) for line in proc.stdout.splitlines()]


def census_argv(report, frames, *extra):
    return ["run", CENSUS, "--firmware", str(FIRMWARE / "census_stereo.elf"), "--report", str(report), *extra,
            "--", "--frames", str(frames)]


def test_runs_equal_separate_processes_in_order(stereovp, tmp_path):
    # Two different runs, then the first again: a child must not inherit
    # simulation state from an earlier one (each elaborates its own SoC).
    argvs = [census_argv(tmp_path / "a.json", 1, "--timing-only"),
             census_argv(tmp_path / "b.json", 2, "--set", "components.ddr.efficiency=0.4", "--timing-only"),
             census_argv(tmp_path / "c.json", 1, "--timing-only")]
    answers = serve([request(a, tmp_path, n) for a, n in zip(argvs, "abc")])
    assert answers == [{"status": 0}] * 3
    loader = []
    for name, frames, extra in (("a", 1, []), ("b", 2, ["--set", "components.ddr.efficiency=0.4"])):
        r = stereovp("run", CENSUS, *extra, "--timing-only", firmware="census_stereo", argv=["--frames", frames])
        assert r.rc == 0, r.err
        loader.append(r.report["wall_time"]["startup"]["before_main_s"])
        batch = json.loads((tmp_path / f"{name}.json").read_text())
        assert without_wall_time(batch) == without_wall_time(r.report)
        assert (tmp_path / f"{name}.out").read_text() == r.out  # the UART's output, on the request's stdout
    assert without_wall_time(json.loads((tmp_path / "c.json").read_text())) == \
        without_wall_time(json.loads((tmp_path / "a.json").read_text()))
    # Start-up is counted from the fork: the loader (the dynamic linking of
    # SystemC, OpenCV and the rest, tens of ms, in every separate process) ran
    # once, in the server. A comparison, not a bound: the machine may be loaded.
    forked = json.loads((tmp_path / "c.json").read_text())["wall_time"]["startup"]["before_main_s"]
    assert forked < min(loader) / 2, (forked, loader)


def test_bad_input_keeps_its_status_and_bad_requests_are_answered(tmp_path):
    answers = serve([request(["run", "missing.yaml", "--firmware", "x.elf"], tmp_path, "missing"),
                     "not json", json.dumps({"argv": ["run", 3], "stdout": "o", "stderr": "e"}),
                     request(["--version"], tmp_path / "no-such-dir", "v"),
                     request(["--version"], tmp_path, "version")])
    assert answers[0] == {"status": 2}
    assert "missing.yaml:1:1: error: cannot read file" in (tmp_path / "missing.err").read_text()
    assert "one JSON object per line" in answers[1]["error"]
    assert answers[2] == {"error": "argv holds strings only"}
    assert answers[3]["error"].startswith(f"cannot write {tmp_path / 'no-such-dir'}")
    assert answers[4] == {"status": 0} and "stereovp" in (tmp_path / "version.out").read_text()


def state(pid):
    """The fields of /proc/PID/stat after the command name (state first), None once it is gone."""
    try:
        stat = open(f"/proc/{pid}/stat").read()
    except OSError:
        return None
    return stat[stat.rindex(")") + 2:].split()


def wait_for(condition, what, timeout=30):
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, what
        time.sleep(0.05)


def endless_run(tmp_path):
    """A server running `endless` (it spins until --max-time): the server and its run's pid."""
    argv = ["run", "configs/zu9eg.yaml", "--firmware", str(FIRMWARE / "endless.elf"), "--max-time", "1000s"]
    server = subprocess.Popen([str(BIN), "batch"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, cwd=ROOT)
    server.stdin.write(json.dumps(request(argv, tmp_path, "endless")) + "\n")
    server.stdin.flush()

    def children():
        return [int(p) for p in os.listdir("/proc") if p.isdigit() and (state(p) or [None, 0])[1] == str(server.pid)]

    try:
        wait_for(children, "the run never started")
    except AssertionError:
        server.kill()
        raise
    return server, children()[0]


def gone(pid):
    return (state(pid) or ["Z"])[0] == "Z"


def test_killing_the_server_ends_its_run(tmp_path):
    server, run = endless_run(tmp_path)
    server.kill()
    server.wait()
    wait_for(lambda: gone(run), "the run outlived its server")


def test_a_server_nobody_reads_ends_with_its_run(tmp_path):
    # The sweep was killed: the pipe of answers has no reader.
    server, run = endless_run(tmp_path)
    try:
        server.stdout.close()
        wait_for(lambda: gone(run), "the run went on with nobody to answer")
        assert server.wait(timeout=30) == 0
    finally:
        server.kill()
