#!/usr/bin/env python3
"""Points per hour of `stereovp sweep` on the census 640x480 one-frame point
(census_stereo -- --frames 1, full mode: pixels computed), beside the peer: the
same points as plain `stereovp run --set ...` processes, as many at a time,
each validating its own config (distinct points: no cache hit), in one run.
The sweep's per-point cost is split into start-up, simulation and shutdown
(the runs' report.json wall_time), the rest of the run process (spawn, exit,
temporary files), and the coordinator's validation and result writing.

usage: bench/sweep_speed.py [BUILD_DIR] [--points N] [-j J]
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "configs/census_640x480.yaml"


def efficiencies(n):
    """n distinct DDR efficiencies: distinct points that all stream one frame."""
    return [round(0.5 + 0.4 * i / max(1, n - 1), 6) for i in range(n)]


def sweep(vp, elf, n, jobs, tmp):
    spec = tmp / "spec.yaml"
    values = ", ".join(str(e) for e in efficiencies(n))
    spec.write_text(f"base: {CONFIG}\nfirmware: {elf}\nargs: [--frames, 1]\nmax_time: 1s\n"
                    f"parameters:\n  eff: {{set: components.ddr.efficiency, values: [{values}]}}\n")
    t0 = time.perf_counter()
    subprocess.run([str(vp), "sweep", str(spec), "-o", str(tmp / "out"), "-j", str(jobs)], check=True,
                   capture_output=True)
    wall = time.perf_counter() - t0
    points = sorted((tmp / "out" / "points").iterdir())
    results = [json.loads((p / "result.json").read_text()) for p in points]
    reports = [json.loads((p / "report.json").read_text())["wall_time"] for p in points]
    assert len(results) == n and all(r["row"]["status"] == "ok" for r in results)
    timing = json.loads((tmp / "out" / "timing.json").read_text())
    return wall, results, reports, timing


def peer(vp, elf, n, jobs, tmp):
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp / "cache")}

    def one(i_eff):
        i, eff = i_eff
        subprocess.run([str(vp), "run", str(CONFIG), "--firmware", str(elf), "--set",
                        f"components.ddr.efficiency={eff}", "--report", str(tmp / f"peer{i}.json"),
                        "--report-level", "summary", "--", "--frames", "1"],
                       check=True, capture_output=True, env=env)

    t0 = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        list(pool.map(one, enumerate(efficiencies(n))))
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--points", type=int, default=40)
    ap.add_argument("-j", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    build = Path(a.build).resolve()
    vp, elf = build / "platform/stereovp", build / "sw/apps/census_stereo.elf"
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        wall, results, reports, timing = sweep(vp, elf, a.points, a.j, tmp)
        peer_wall = peer(vp, elf, a.points, a.j, tmp)
    n = a.points
    med = {k: statistics.median(r[k] for r in reports) for k in ("startup_s", "simulation_s", "shutdown_s")}
    process = statistics.median(r["wall_s"] for r in results)
    rest = process - sum(med.values())
    print(f"census 640x480, 1 frame, full mode, {n} points, {a.j} at a time")
    print(f"sweep: {wall:.1f} s, {n / wall * 3600:.0f} points/hour")
    print(f"peer (stereovp run --set per point, validator per point): {peer_wall:.1f} s, "
          f"{n / peer_wall * 3600:.0f} points/hour")
    print(f"ratio sweep / peer: {peer_wall / wall:.2f}")
    print(f"per point (median of the runs): process {process * 1e3:.1f} ms = start-up {med['startup_s'] * 1e3:.1f} "
          f"+ simulation {med['simulation_s'] * 1e3:.1f} + shutdown {med['shutdown_s'] * 1e3:.1f} "
          f"+ spawn/exit/files {rest * 1e3:.1f} ms")
    print(f"coordinator per point: validation {timing['validate_s'] / n * 1e3:.1f} ms, "
          f"result writing {timing['store_s'] / n * 1e3:.1f} ms; table {timing['table_s'] * 1e3:.1f} ms once")


if __name__ == "__main__":
    main()
