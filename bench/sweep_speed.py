#!/usr/bin/env python3
"""Points per hour of `stereovp sweep`, beside the peer in the same run: the same
points as plain `stereovp run --set ...` processes, as many at a time, each
validating its own config (distinct points: no cache hit).

Cases: the census 640x480 one-frame point (census_stereo -- --frames 1) in full
mode (pixels computed) and timing-only (`timing_only: true`), and the 1080p
XfOpenCV StereoBM point (xf_stereo, identity calibration, one frame) in
timing-only mode. Points differ in components.ddr.efficiency. The sweep's
per-point cost is split into start-up, simulation and shutdown (the runs'
report.json wall_time), the rest of the run process (spawn, exit, temporary
files), and the coordinator's validation and result writing.

usage: bench/sweep_speed.py [BUILD_DIR] [--points N] [-j J] [--case NAME ...]
"""
import argparse
import concurrent.futures
import json
import os
import random
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def efficiencies(n):
    """n distinct DDR efficiencies: distinct points that all stream one frame."""
    return [round(0.5 + 0.4 * i / max(1, n - 1), 6) for i in range(n)]


def census(build, tmp):
    return {"config": ROOT / "configs/census_640x480.yaml", "firmware": build / "sw/apps/census_stereo.elf",
            "args": ["--frames", "1"], "loads": []}


def xf_bm_1080p(build, tmp):
    vp = build / "platform/stereovp"
    calib = tmp / "identity.bin"
    subprocess.run([str(vp), "calibrate", "--identity", "1920x1080", "--params", str(calib)], check=True,
                   capture_output=True)
    rng = random.Random(1)
    image = tmp / "noise.pgm"
    image.write_bytes(b"P5 1920 1080 255\n" + bytes(rng.randrange(256) for _ in range(1920 * 1080)))
    return {"config": ROOT / "configs/zu9eg_xf_bm_1080p.yaml", "firmware": build / "sw/apps/xf_stereo_bm.elf",
            "args": ["--algo", "bm", "--width", "1920", "--height", "1080", "--frames", "1"],
            "loads": [f"{calib}@calib", f"{image}@left", f"{image}@right"]}


CASES = {"census-full": (census, False), "census-timing-only": (census, True), "xf-bm-1080p-timing-only": (xf_bm_1080p, True)}


def sweep(vp, point, timing_only, n, jobs, tmp):
    spec = tmp / "spec.yaml"
    values = ", ".join(str(e) for e in efficiencies(n))
    spec.write_text(f"base: {point['config']}\nfirmware: {point['firmware']}\nargs: {json.dumps(point['args'])}\n"
                    f"load: {json.dumps(point['loads'])}\nmax_time: 1s\ntiming_only: {str(timing_only).lower()}\n"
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


def peer(vp, point, timing_only, n, jobs, tmp):
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp / "cache")}
    loads = [flag for load in point["loads"] for flag in ("--load", load)]

    def one(i_eff):
        i, eff = i_eff
        subprocess.run([str(vp), "run", str(point["config"]), "--firmware", str(point["firmware"]), "--set",
                        f"components.ddr.efficiency={eff}", "--report", str(tmp / f"peer{i}.json"),
                        "--report-level", "summary", "--uart-out", str(tmp / f"uart{i}.txt"), *loads,
                        *(["--timing-only"] if timing_only else []), "--", *point["args"]],
                       check=True, capture_output=True, env=env)

    t0 = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        list(pool.map(one, enumerate(efficiencies(n))))
    return time.perf_counter() - t0


def run_case(name, build, n, jobs):
    make, timing_only = CASES[name]
    vp = build / "platform/stereovp"
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        point = make(build, tmp)
        wall, results, reports, timing = sweep(vp, point, timing_only, n, jobs, tmp)
        peer_wall = peer(vp, point, timing_only, n, jobs, tmp)
    med = {k: statistics.median(r[k] for r in reports) for k in ("startup_s", "simulation_s", "shutdown_s")}
    process = statistics.median(r["wall_s"] for r in results)
    rest = process - sum(med.values())
    print(f"{name}: {n} points, {jobs} at a time")
    print(f"  sweep: {wall:.1f} s, {n / wall * 3600:.0f} points/hour")
    print(f"  peer (stereovp run --set per point, validator per point): {peer_wall:.1f} s, "
          f"{n / peer_wall * 3600:.0f} points/hour")
    print(f"  ratio sweep / peer: {peer_wall / wall:.2f}")
    print(f"  per point (median of the runs): process {process * 1e3:.1f} ms = start-up {med['startup_s'] * 1e3:.1f} "
          f"+ simulation {med['simulation_s'] * 1e3:.1f} + shutdown {med['shutdown_s'] * 1e3:.1f} "
          f"+ spawn/exit/files {rest * 1e3:.1f} ms")
    print(f"  coordinator per point: validation {timing['validate_s'] / n * 1e3:.1f} ms, "
          f"result writing {timing['store_s'] / n * 1e3:.1f} ms; table {timing['table_s'] * 1e3:.1f} ms once")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--points", type=int, default=40)
    ap.add_argument("-j", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--case", action="append", choices=sorted(CASES), help="default: every case")
    a = ap.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.1f}")
    for name in a.case or CASES:
        run_case(name, Path(a.build).resolve(), a.points, a.j)
    print(f"load average after: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
