"""`stereovp plot DIR` headless (Agg): the PNGs and the page exist, and each
front is the non-dominated set computed here by brute force."""
import csv
import os
import random
import subprocess
import sys

import pytest

from conftest import ROOT

from gen.sweep import table

pytest.importorskip("matplotlib")


def dominated(a, b, y_max):
    """b dominates a: no worse in both figures, better in one (x lower; y higher if y_max)."""
    ya, yb = (a[1], b[1]) if y_max else (-a[1], -b[1])
    return b[0] <= a[0] and yb >= ya and (b[0] < a[0] or yb > ya)


def brute_front(points, y_max):
    return {p for p in points if not any(dominated(p, q, y_max) for q in points)}


@pytest.fixture
def results(tmp_path):
    rng = random.Random(3)
    rows = []
    for i in range(60):
        lut = rng.choice([4000, 5000, 6000, 7000, 8000, 9000])   # ties in x on purpose
        rows.append({"point": f"p{i}", "status": "ok", "p.clock": rng.choice(["100MHz", "200MHz"]),
                     "p.pu": rng.choice([5, 13, 65]), "fps_measured": float(rng.randrange(50, 400)),
                     "latency_s": rng.randrange(1, 40) / 1000.0, "lut": lut, "bram18k": rng.randrange(10, 20)})
    rows.append(dict(rows[0], point="copy"))          # an identical point: on the front iff the original is
    rows.append({"point": "bad", "status": "invalid", "error": "x"})
    table.write(str(tmp_path), rows)
    return tmp_path, rows


def test_fronts_are_the_non_dominated_sets(results):
    d, rows = results
    r = subprocess.run([sys.executable, "-m", "gen.sweep", "plot", str(d)], cwd=ROOT, capture_output=True,
                       text=True, env={**os.environ, "MPLBACKEND": "Agg", "DISPLAY": ""})
    assert r.returncode == 0, r.stderr
    ok = [x for x in rows if x["status"] == "ok"]
    for name, xcol, ycol, y_max in (("front_fps_lut", "lut", "fps_measured", True),
                                    ("front_fps_bram", "bram18k", "fps_measured", True),
                                    ("front_latency_lut", "lut", "latency_s", False)):
        with open(d / "plots" / f"{name}.csv", newline="") as fh:
            got = {(float(x[xcol]), float(x[ycol])) for x in csv.DictReader(fh)}
        with open(d / "plots" / f"{name}.csv", newline="") as fh:
            count = sum(1 for _ in csv.DictReader(fh))
        want_points = [x for x in ok if (x[xcol], x[ycol]) in brute_front({(x[xcol], x[ycol]) for x in ok}, y_max)]
        assert got == {(float(x[xcol]), float(x[ycol])) for x in want_points}, name
        assert count == len(want_points), name               # identical copies stay on it
        png = (d / "plots" / f"{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    assert (d / "plots" / "sensitivity.png").read_bytes()[:4] == b"\x89PNG"
    page = (d / "plots" / "index.html").read_text()
    for img in ("front_fps_lut.png", "front_fps_bram.png", "front_latency_lut.png", "sensitivity.png"):
        assert f'src="{img}"' in page
    assert "61 points that ran to completion" in page
    assert "<td>clock</td>" in page and "<td>pu</td>" in page


def test_plot_without_results_is_bad_input(tmp_path):
    r = subprocess.run([sys.executable, "-m", "gen.sweep", "plot", str(tmp_path)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert f"{tmp_path}:1:1: error: no results.csv here: run `stereovp sweep` first" in r.stderr
