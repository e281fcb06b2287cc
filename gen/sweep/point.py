"""Running one point: the stereovp binary on a resolved config.

Standard library only and free of files shared with the coordinator, so a
Dask worker can run it from a pickled copy: the job carries the resolved
config, the run happens in a temporary directory, the result comes back as
data and the coordinator writes it.

Locally each worker keeps a BatchServer (`stereovp batch`): the runs are
forked from one loaded process instead of one exec per point, the same run
otherwise (platform/batch.h).
"""
from __future__ import annotations

import json
import os
import select
import subprocess
import tempfile
import time
from typing import Any, Dict, List, Optional, Tuple

# A simulated --max-time bounds every run; this only guards against a wedged process.
WALL_TIMEOUT_S = 3600


class BatchServer:
    """One `stereovp batch` process; started on first use, again after a failure."""

    def __init__(self, binary: str):
        self.binary = binary
        self.proc: Optional[subprocess.Popen] = None

    def run(self, argv: List[str], out: str, err: str, timeout: float) -> Tuple[int, str]:
        """The run's exit status (-signal when killed), or -1 and why it did not run."""
        if self.proc is None:
            try:
                self.proc = subprocess.Popen([self.binary, "batch"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                             stderr=subprocess.DEVNULL)
            except OSError as exc:
                return -1, f"stereovp: cannot start {self.binary}: {exc.strerror}"
        try:
            self.proc.stdin.write((json.dumps({"argv": argv, "stdout": out, "stderr": err}) + "\n").encode())
            self.proc.stdin.flush()
            ready, _, _ = select.select([self.proc.stdout], [], [], timeout)
            line = self.proc.stdout.readline() if ready else b""
        except OSError:
            line, ready = b"", True
        if not line:
            self.close(kill=True)
            return -1, (f"stereovp: killed after {timeout:.0f} s of wall time" if not ready
                        else "stereovp: the batch server ended unexpectedly")
        answer = json.loads(line)
        if "error" in answer:
            return -1, f"stereovp batch: {answer['error']}"
        return (-answer["signal"], "") if "signal" in answer else (answer["status"], "")

    def close(self, kill: bool = False) -> None:
        if self.proc is None:
            return
        if kill:
            self.proc.kill()   # its running child dies with it (PR_SET_PDEATHSIG)
        else:
            self.proc.stdin.close()
        self.proc.wait()
        self.proc.stdout.close()
        self.proc = None


def _spawn(argv: List[str], binary: str, err_path: str) -> Tuple[int, str]:
    try:
        with open(err_path, "w", encoding="utf-8") as err:
            proc = subprocess.run([binary, *argv], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=err,
                                  timeout=WALL_TIMEOUT_S)
        return proc.returncode, ""
    except subprocess.TimeoutExpired:
        return -1, f"stereovp: killed after {WALL_TIMEOUT_S} s of wall time"
    except OSError as exc:
        return -1, f"stereovp: cannot start {binary}: {exc.strerror}"


def run_point(job: Dict[str, Any], server: Optional[BatchServer] = None) -> Dict[str, Any]:
    """job: bin, firmware, args, max_time, config (resolved JSON text), extra (flags).

    Returns exit_status, report (dict or None) and report_text (the file as the
    VP wrote it), stderr (its last lines), and
    the wall time of the run split into start-up, simulation and the rest."""
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="stereovp-point-") as tmp:
        config = os.path.join(tmp, "config.json")
        report = os.path.join(tmp, "report.json")
        err_path = os.path.join(tmp, "stderr.txt")
        with open(config, "w", encoding="utf-8") as fh:
            fh.write(job["config"])
        argv = ["run", config, "--firmware", job["firmware"], "--max-time", job["max_time"],
                "--report", report, "--report-level", "summary", "--uart-out", os.path.join(tmp, "uart.txt"),
                *job.get("extra", []), "--", *job["args"]]
        if server is None:
            status, why = _spawn(argv, job["bin"], err_path)
        else:
            status, why = server.run(argv, os.devnull, err_path, WALL_TIMEOUT_S)
        try:
            with open(err_path, encoding="utf-8", errors="replace") as fh:
                err = fh.read()
        except OSError:
            err = ""
        err = "\n".join(line for line in (err.strip(), why) if line)
        data, text = None, None
        try:
            with open(report, encoding="utf-8") as fh:
                text = fh.read()
            data = json.loads(text)
        except (OSError, ValueError):
            text = None   # no report, or a cut one: the row says the run failed
    return {"exit_status": status, "report": data, "report_text": text,
            "stderr": "\n".join(err.strip().splitlines()[-20:]), "wall_s": time.monotonic() - started,
            "pid": os.getpid()}
