"""One table row per point: its parameters and what its run's report says.

Column names: `point`, `status` (ok, failed, invalid), `exit_status`, `end`,
`error`, `p.<parameter>`, the pipeline's figures, per interconnect link and
memory target its busy fraction and waits, and the blocks' resources summed.
Only simulated quantities: wall-clock times stay out, so a table is the same
for the same spec wherever and however often it runs.
"""
from __future__ import annotations

from typing import Any, Dict, List, Optional

from .design import Point

RESOURCES = ("lut", "ff", "bram18k", "dsp")


def row(point: Point, exit_status: Optional[int], report: Optional[Dict[str, Any]],
        error: str = "") -> Dict[str, Any]:
    out: Dict[str, Any] = {"point": point.id}
    if exit_status is None:
        out.update(status="invalid", exit_status=2, end="bad_input")
    else:
        ok = exit_status == 0 and report is not None
        out.update(status="ok" if ok else "failed", exit_status=exit_status, end=(report or {}).get("end", "none"))
        if exit_status == 0 and report is None:
            error = error or "the run wrote no report"
    out["error"] = error
    for name, value in point.params.items():
        out[f"p.{name}"] = value
    if report:
        out.update(_pipeline(report.get("pipeline", {})))
        out["sim_time_s"] = report.get("sim_time_s")
        out.update(_bus(report.get("bus", {})))
        out.update(_resources(report.get("components", {})))
    return out


def _pipeline(p: Dict[str, Any]) -> Dict[str, Any]:
    measured, analytic = p.get("measured", {}), p.get("analytic", {})
    return {
        "frames": p.get("frames"),
        "fps_measured": measured.get("fps"),
        "frame_s": measured.get("frame_s"),
        "latency_s": measured.get("first_frame_s"),
        "fps_analytic": analytic.get("fps"),
        "bound_by": analytic.get("bound_by"),
        "critical_stage": p.get("critical_stage"),
        "critical_utilisation": next((s.get("utilisation") for s in p.get("stages", [])
                                      if s.get("name") == p.get("critical_stage")), None),
        "bottleneck": p.get("bottleneck", ""),
    }


def _bus(bus: Dict[str, Any]) -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    entries = sorted(bus.get("links", {}).items()) + sorted(bus.get("targets", {}).items())
    for name, e in entries:
        out[f"{name}.busy"] = e.get("busy_fraction")
        out[f"{name}.wait_mean_ns"] = _ns(e.get("wait_mean_ps"))
        out[f"{name}.wait_max_ns"] = _ns(e.get("wait_max_ps"))
    return out


def _ns(ps: Optional[float]) -> Optional[float]:
    return None if ps is None else ps / 1000.0


def _resources(components: Dict[str, Any]) -> Dict[str, Any]:
    totals = {k: 0 for k in RESOURCES}
    for stats in components.values():
        res = stats.get("resources") if isinstance(stats, dict) else None
        for k in RESOURCES:
            if res and res.get(k) is not None:
                totals[k] += res[k]
    return totals


def columns(rows: List[Dict[str, Any]]) -> List[str]:
    """Every key of every row, first-seen order (rows of failed points have fewer)."""
    names: List[str] = []
    seen = set()
    for r in rows:
        for k in r:
            if k not in seen:
                seen.add(k)
                names.append(k)
    return names
