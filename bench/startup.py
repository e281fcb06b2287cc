#!/usr/bin/env python3
"""Where the wall time of a short run goes: a one-frame 640x480 census run
(census_stereo -- --frames 1 on configs/census_640x480.yaml), PGM inputs, warm
config cache. The VP measures its own phases (report.json `wall_time`):
start-up from process start to sc_start (with its parts), simulation, and
shutdown up to the report; this script adds the process's wall time seen from
outside. Median of --runs runs; then one run each with a cold cache (the Python
validator) and with JPG inputs (the OpenCV module) for comparison.

usage: bench/startup.py [BUILD_DIR] [--runs N]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")
CONFIG = ROOT / "configs/census_640x480.yaml"
PARTS = ("before_main_s", "config_s", "firmware_s", "elaboration_s", "images_s")


def other(wall):
    """Start-up outside the named parts: command-line parsing, SystemC's own set-up."""
    return wall["startup_s"] - sum(wall["startup"][p] for p in PARTS)


def run(vp, elf, tmp, loads, env):
    report = tmp / "report.json"
    cmd = [str(vp), "run", str(CONFIG), "--firmware", str(elf), *loads,
           "--dump", f"disparity:640x480:pgm8@{tmp / 'disparity.pgm'}", "--report", str(report), "--", "--frames", "1"]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=env)
    outside = time.perf_counter() - t0
    wall = json.loads(report.read_text())["wall_time"]
    return wall, outside


def line(name, wall, outside):
    total = wall["startup_s"] + wall["simulation_s"] + wall["shutdown_s"]
    parts = ", ".join(f"{p[:-2]} {wall['startup'][p] * 1e3:.1f}" for p in PARTS)
    return (f"{name}: start-up {wall['startup_s'] * 1e3:.1f} ms ({100 * wall['startup_s'] / total:.0f}%) "
            f"[{parts}, other {wall.get('other_s', other(wall)) * 1e3:.1f}], simulation {wall['simulation_s'] * 1e3:.1f} ms, "
            f"shutdown {wall['shutdown_s'] * 1e3:.1f} ms; process {outside * 1e3:.1f} ms from outside")


def median_wall(samples):
    med = {k: statistics.median(s[0][k] for s in samples) for k in ("startup_s", "simulation_s", "shutdown_s")}
    med["startup"] = {p: statistics.median(s[0]["startup"][p] for s in samples) for p in PARTS}
    med["other_s"] = statistics.median(other(s[0]) for s in samples)
    return med, statistics.median(s[1] for s in samples)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--runs", type=int, default=9)
    a = ap.parse_args()
    build = Path(a.build)
    vp, elf = build / "platform/stereovp", build / "sw/apps/census_stereo.elf"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        env = dict(os.environ, XDG_CACHE_HOME=str(tmp / "cache"))
        jpg = ["--load", f"{ALOE / 'aloeL.jpg'}@left:640x480", "--load", f"{ALOE / 'aloeR.jpg'}@right:640x480"]
        # stereovp makes the PGM inputs itself: Aloe resized to 640x480 as the firmware's frames.
        subprocess.run([str(vp), "run", str(CONFIG), "--firmware", str(elf), *jpg,
                        "--dump", f"left:640x480:pgm8@{tmp / 'left.pgm'}",
                        "--dump", f"right:640x480:pgm8@{tmp / 'right.pgm'}", "--", "--frames", "1"],
                       check=True, capture_output=True, env=env)
        pgm = ["--load", f"{tmp / 'left.pgm'}@left", "--load", f"{tmp / 'right.pgm'}@right"]
        samples = [run(vp, elf, tmp, pgm, env) for _ in range(a.runs)]
        print(line(f"warm cache, PGM, median of {a.runs}", *median_wall(samples)))
        cold = dict(env, XDG_CACHE_HOME=str(tmp / "cold"))
        print(line("cold cache (validator runs), PGM", *run(vp, elf, tmp, pgm, cold)))
        print(line("warm cache, JPG + resize (OpenCV module)", *run(vp, elf, tmp, jpg, env)))


if __name__ == "__main__":
    main()
