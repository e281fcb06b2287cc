"""Running a sweep: validate every point, run the new ones, write the table.

DIR/points/<id>/ holds each finished point (result.json, the report, the
run's last stderr lines); <id> hashes what the run depends on (design.point_id),
so an interrupted or extended sweep reruns nothing it has.  Points run on
local worker threads (each forks its runs from one `stereovp batch` process) or on a Dask
distributed cluster; either way run_point does the work and this process
writes the files, so both give the same table.
"""
from __future__ import annotations

import concurrent.futures
import json
import os
import sys
import threading
import time
from typing import Any, Callable, Dict, Iterator, List, Optional, Tuple

from .. import catalog as catalog_mod
from ..catalog_hash import catalog_hash
from ..config import validate_tree
from ..errors import GenError
from ..yamlnode import Node, load_file
from . import design as design_mod
from . import table
from .point import BatchServer, run_point
from .progress import Progress
from .rows import row
from .spec import Spec, load_spec


class SetupError(Exception):
    """Something missing around the sweep (exit 1), not bad input."""


def run(spec_path: str, out_dir: str, workers: int, scheduler: Optional[str],
        extra: List[str]) -> int:
    started = time.monotonic()
    timing = {"validate_s": 0.0, "store_s": 0.0}
    spec = load_spec(spec_path)
    cat = catalog_mod.load()
    base = load_file(spec.base)   # parsed once: each point validates from this tree
    design = design_mod.build(spec, cat, base)
    binary = os.environ.get("STEREOVP_BIN", "")
    if not os.access(binary, os.X_OK):
        raise SetupError("STEREOVP_BIN does not name the stereovp executable: run this as `stereovp sweep`")
    points_dir = os.path.join(out_dir, "points")
    os.makedirs(points_dir, exist_ok=True)
    count, note = design_mod.describe(spec, design)
    print(f"stereovp sweep: {count} points ({spec.design}){'; ' + note if note else ''}", file=sys.stderr)
    rows: Dict[int, Dict[str, Any]] = {}
    todo = []
    for point in design.points:
        done = _finished(points_dir, point)
        if done is None:
            todo.append(point)
        else:
            rows[point.index] = done
    progress = Progress(total=len(design.points), done=len(rows), resumed=len(rows),
                        failed=sum(r["status"] != "ok" for r in rows.values()))
    lock = threading.Lock()

    def prepare(point: design_mod.Point) -> Dict[str, Any]:
        t0 = time.monotonic()
        job_or_row = _prepare(spec, base, point, cat, binary, extra)
        with lock:
            timing["validate_s"] += time.monotonic() - t0
        return job_or_row

    outcomes = _dask_results(todo, prepare, scheduler) if scheduler else _local_results(todo, prepare, workers)
    for point, outcome in outcomes:
        t0 = time.monotonic()
        result = None if "row" in outcome else outcome
        r = outcome["row"] if result is None else row(point, result["exit_status"], result["report"],
                                                       _failure(result))
        rows[point.index] = _store(points_dir, point, r, result)
        timing["store_s"] += time.monotonic() - t0
        progress.advance(r["status"] != "ok")
    progress.finish()
    ordered = [rows[p.index] for p in design.points]
    t0 = time.monotonic()
    paths = table.write(out_dir, ordered)
    timing.update(table_s=time.monotonic() - t0, wall_s=time.monotonic() - started, points=len(todo))
    # Wall-clock figures (bench/sweep_speed.py), kept out of the deterministic table.
    _write_json(os.path.join(out_dir, "timing.json"), timing)
    for path in paths:
        print(f"stereovp sweep: wrote {path}", file=sys.stderr)
    return 0


def _prepare(spec: Spec, base: Node, point: design_mod.Point, cat: Any, binary: str,
             extra: List[str]) -> Dict[str, Any]:
    """The point's job (has "config"), or its row when the validator (or its expressions) reject it."""
    if point.error:
        return row(point, None, None, point.error)
    try:
        resolved = validate_tree(base, point.sets, catalog=cat)
    except GenError as exc:
        return row(point, None, None, "; ".join(str(d) for d in exc.diagnostics))
    resolved["_catalog_hash"] = catalog_hash()
    return {"bin": binary, "firmware": spec.firmware, "args": spec.args, "max_time": spec.max_time,
            "config": json.dumps(resolved), "extra": [*extra, *(["--timing-only"] if spec.timing_only else []),
                      *(flag for load in spec.loads for flag in ("--load", load))]}


def _failure(result: Dict[str, Any]) -> str:
    """The line of the run's stderr that says what went wrong."""
    if result["exit_status"] == 0:
        return ""
    lines = result["stderr"].splitlines()
    marked = [l for l in lines if "error" in l or l.startswith("stereovp:")]
    return (marked or lines or [f"exit status {result['exit_status']}"])[-1]


def _finished(points_dir: str, point: design_mod.Point) -> Optional[Dict[str, Any]]:
    path = os.path.join(points_dir, point.id, "result.json")
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)["row"]
    except (OSError, ValueError, KeyError):
        return None


def _store(points_dir: str, point: design_mod.Point, r: Dict[str, Any],
           result: Optional[Dict[str, Any]]) -> Dict[str, Any]:
    """Writes the point's files; result.json last (renamed into place): its presence means done."""
    d = os.path.join(points_dir, point.id)
    os.makedirs(d, exist_ok=True)
    if result is not None:
        if result["report_text"] is not None:
            _write_text(os.path.join(d, "report.json"), result["report_text"])
        with open(os.path.join(d, "stderr.txt"), "w", encoding="utf-8") as fh:
            fh.write(result["stderr"] + "\n")
    done = {"row": r, "sets": point.sets}
    if result is not None:
        done.update(wall_s=result["wall_s"], ran_in_pid=result["pid"])
    _write_json(os.path.join(d, "result.json"), done)
    return r


def _write_json(path: str, data: Any) -> None:
    _write_text(path, json.dumps(data, indent=1))


def _write_text(path: str, text: str) -> None:
    with open(path + ".tmp", "w", encoding="utf-8") as fh:
        fh.write(text)
    os.replace(path + ".tmp", path)


Outcomes = Iterator[Tuple[design_mod.Point, Dict[str, Any]]]
Prepare = Callable[[design_mod.Point], Dict[str, Any]]


def _local_results(points: List[design_mod.Point], prepare: Prepare, workers: int) -> Outcomes:
    """Validation runs in the workers too, beside the other points' runs; each
    worker thread forks its runs from its own `stereovp batch` server."""
    local = threading.local()
    servers: List[BatchServer] = []
    servers_lock = threading.Lock()

    def work(point: design_mod.Point) -> Dict[str, Any]:
        job = prepare(point)
        if "config" not in job:
            return {"row": job}
        if not hasattr(local, "server"):
            local.server = BatchServer(job["bin"])
            with servers_lock:
                servers.append(local.server)
        return run_point(job, local.server)

    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
            futures = {pool.submit(work, point): point for point in points}
            for future in concurrent.futures.as_completed(futures):
                yield futures[future], future.result()
    finally:
        for server in servers:
            server.close()


def _dask_results(points: List[design_mod.Point], prepare: Prepare, scheduler: str) -> Outcomes:
    try:
        import cloudpickle
        from distributed import Client, as_completed
    except ImportError as exc:
        raise SetupError(f"--dask needs dask.distributed (apt-get install python3-distributed): {exc}") from None
    from . import point as point_module
    # Workers need only the binary and the firmware at the same paths, not this package.
    cloudpickle.register_pickle_by_value(point_module)
    try:
        client = Client(scheduler, timeout=30)
    except (OSError, TimeoutError) as exc:
        raise SetupError(f"--dask {scheduler}: cannot reach the scheduler: {exc}") from None
    jobs = []
    for point in points:
        job = prepare(point)
        if "config" in job:
            jobs.append((point, job))
        else:
            yield point, {"row": job}
    with client:
        futures = client.map(run_point, [job for _, job in jobs], pure=False)
        owner = {f.key: point for f, (point, _) in zip(futures, jobs)}
        for future in as_completed(futures):
            yield owner[future.key], future.result()
