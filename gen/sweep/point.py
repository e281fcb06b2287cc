"""Running one point: the stereovp binary on a resolved config.

Standard library only and free of files shared with the coordinator, so a
Dask worker can run it from a pickled copy: the job carries the resolved
config, the run happens in a temporary directory, the result comes back as
data and the coordinator writes it.
"""
from __future__ import annotations

import json
import os
import subprocess
import tempfile
import time
from typing import Any, Dict

# A simulated --max-time bounds every run; this only guards against a wedged process.
WALL_TIMEOUT_S = 3600


def run_point(job: Dict[str, Any]) -> Dict[str, Any]:
    """job: bin, firmware, args, max_time, config (resolved JSON text), extra (flags).

    Returns exit_status, report (dict or None), stderr (its last lines), and
    the wall time of the run split into start-up, simulation and the rest."""
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="stereovp-point-") as tmp:
        config = os.path.join(tmp, "config.json")
        report = os.path.join(tmp, "report.json")
        with open(config, "w", encoding="utf-8") as fh:
            fh.write(job["config"])
        cmd = [job["bin"], "run", config, "--firmware", job["firmware"], "--max-time", job["max_time"],
               "--report", report, "--report-level", "summary", "--uart-out", os.path.join(tmp, "uart.txt"),
               *job.get("extra", []), "--", *job["args"]]
        try:
            proc = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                                  timeout=WALL_TIMEOUT_S)
            status, err = proc.returncode, proc.stderr
        except subprocess.TimeoutExpired:
            status, err = -1, f"stereovp: killed after {WALL_TIMEOUT_S} s of wall time"
        except OSError as exc:
            status, err = -1, f"stereovp: cannot start {job['bin']}: {exc.strerror}"
        data = None
        try:
            with open(report, encoding="utf-8") as fh:
                data = json.load(fh)
        except (OSError, ValueError):
            pass   # no report, or a cut one: the row says the run failed
    return {"exit_status": status, "report": data, "stderr": "\n".join(err.strip().splitlines()[-20:]),
            "wall_s": time.monotonic() - started, "pid": os.getpid()}
