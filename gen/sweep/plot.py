"""`stereovp plot DIR`: Pareto fronts and per-parameter sensitivity of a sweep.

Reads DIR/results.csv (points whose run ended ok), writes to DIR/plots/:
front_fps_lut.png, front_fps_bram.png, front_latency_lut.png with the front's
points as CSV beside each, sensitivity.png and index.html.  A point is on a
front when no other point is at least as good in both figures and better in
one (fps: higher is better; LUT, BRAM18K, latency: lower).
"""
from __future__ import annotations

import csv
import html
import os
from typing import Any, Dict, List, Sequence, Tuple

from ..errors import Diagnostic, GenError, Loc
from .table import read_csv
from .values import as_number

# name, x column, x label, y column, y label, y higher is better
FRONTS = (
    ("front_fps_lut", "lut", "LUT", "fps_measured", "measured fps", True),
    ("front_fps_bram", "bram18k", "BRAM18K", "fps_measured", "measured fps", True),
    ("front_latency_lut", "lut", "LUT", "latency_s", "first-frame latency (s)", False),
)


def pareto(points: Sequence[Tuple[float, float]], y_max: bool) -> List[int]:
    """Indices of the non-dominated points, x minimised, y maximised (or minimised), by x."""
    sign = -1.0 if y_max else 1.0
    keyed = sorted(range(len(points)), key=lambda i: (points[i][0], sign * points[i][1]))
    front: List[int] = []
    best = None
    for i in keyed:
        y = sign * points[i][1]
        # An identical copy of a front point is not dominated by it.
        if best is None or y < best or (front and points[i] == points[front[-1]]):
            front.append(i)
            best = y
    return front


def run(directory: str, output: Any = None) -> int:
    path = os.path.join(directory, "results.csv")
    if not os.path.isfile(path):
        raise GenError([Diagnostic(Loc(directory, 1, 1), "", "no results.csv here: run `stereovp sweep` first")])
    rows = [r for r in read_csv(path) if r.get("status") == "ok" and r.get("fps_measured") is not None]
    out = output or os.path.join(directory, "plots")
    os.makedirs(out, exist_ok=True)
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot
    sections = [_front(pyplot, rows, out, *f) for f in FRONTS]
    sections.append(_sensitivity(pyplot, rows, out))
    _page(out, directory, len(rows), sections)
    print(f"stereovp plot: wrote {out}/index.html ({len(rows)} points)")
    return 0


def _front(pyplot: Any, rows: List[Dict[str, Any]], out: str, name: str, xcol: str, xlabel: str,
           ycol: str, ylabel: str, y_max: bool) -> str:
    usable = [r for r in rows if r.get(xcol) is not None and r.get(ycol) is not None]
    xy = [(float(r[xcol]), float(r[ycol])) for r in usable]
    front = pareto(xy, y_max)
    fig, ax = pyplot.subplots(figsize=(6.4, 4.4))
    ax.scatter([p[0] for p in xy], [p[1] for p in xy], s=14, color="0.6", label="points")
    ax.step([xy[i][0] for i in front], [xy[i][1] for i in front], where="post", color="tab:red",
            marker="o", label="Pareto front")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=100, metadata={"Software": None})
    pyplot.close(fig)
    params = sorted({k for r in usable for k in r if k.startswith("p.")})
    header = ["point", xcol, ycol] + params
    with open(os.path.join(out, name + ".csv"), "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(header)
        for i in front:
            writer.writerow([usable[i].get(h, "") for h in header])
    table = _html_table(header, [[usable[i].get(h, "") for h in header] for i in front])
    return f"<h2>{html.escape(ylabel)} vs {html.escape(xlabel)}</h2>\n<img src=\"{name}.png\">\n{table}"


def _sensitivity(pyplot: Any, rows: List[Dict[str, Any]], out: str) -> str:
    """Mean measured fps per value of each parameter (over the other parameters' values)."""
    params = sorted({k for r in rows for k in r if k.startswith("p.")})
    effects = []
    fig, axes = pyplot.subplots(len(params) or 1, 1, figsize=(6.4, 2.6 * max(1, len(params))), squeeze=False)
    for ax, p in zip(axes[:, 0], params):
        groups: Dict[Any, List[float]] = {}
        for r in rows:
            groups.setdefault(r.get(p), []).append(float(r["fps_measured"]))
        keys = sorted(groups, key=_order)
        means = [sum(groups[k]) / len(groups[k]) for k in keys]
        positions = list(range(len(keys)))
        for pos, k in zip(positions, keys):
            ax.scatter([pos] * len(groups[k]), groups[k], s=10, color="0.6")
        ax.plot(positions, means, color="tab:blue", marker="o")
        ax.set_xticks(positions, [str(k) for k in keys])
        ax.set_xlabel(p[2:])
        ax.set_ylabel("fps")
        ax.grid(alpha=0.3)
        effects.append((p[2:], max(means) - min(means) if means else 0.0, len(keys)))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sensitivity.png"), dpi=100, metadata={"Software": None})
    pyplot.close(fig)
    effects.sort(key=lambda e: -e[1])
    table = _html_table(["parameter", "spread of mean fps", "values"],
                        [[n, f"{e:.1f}", c] for n, e, c in effects])
    return "<h2>Sensitivity (mean measured fps per value)</h2>\n<img src=\"sensitivity.png\">\n" + table


def _order(value: Any) -> Tuple[int, float, str]:
    """Numbers (units too: 150MHz) by value, then the rest by name."""
    number = as_number(value)
    return (0, float(number), "") if number is not None else (1, 0.0, str(value))


def _html_table(header: List[str], rows: List[List[Any]]) -> str:
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>\n" for r in rows)
    return f"<table>\n<tr>{head}</tr>\n{body}</table>"


def _page(out: str, directory: str, count: int, sections: List[str]) -> None:
    style = "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #bbb;" \
            "padding:2px 6px;font-size:small}img{display:block;margin:1em 0}"
    text = (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>stereovp sweep</title>"
            f"<style>{style}</style></head><body>\n<h1>stereovp sweep: {html.escape(directory)}</h1>\n"
            f"<p>{count} points that ran to completion.</p>\n" + "\n".join(sections) + "\n</body></html>\n")
    with open(os.path.join(out, "index.html"), "w", encoding="utf-8") as fh:
        fh.write(text)
