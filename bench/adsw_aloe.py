#!/usr/bin/env python3
"""Accuracy of the mini-census + segmentation-based ADSW design (seed 002) run
on the VP (adsw_stereo firmware, configs/adsw_640x480.yaml, D = 64, one frame)
on Middlebury Aloe at 385x333 (x0.3, where D = 64 covers every disparity) and
640x480, with `stereovp eval`; the contribution of each refinement stage from
the frame kernels on the very images the VP read (tools/adsw_reference:
matching alone, refinement with a 3x3 vote, the full 25x25 vote); and OpenCV
StereoBM/SGBM on the same images in the same run (bench/accuracy_aloe).

usage: bench/adsw_aloe.py [BUILD_DIR] [--out DIR] [--size WxH ...]
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")
STAGES = [("matching only (WTA)", ["--stage", "match"]),
          ("+ consistency, 3x3 vote, inpainting", ["--vote", "3"]),
          ("+ consistency, 25x25 vote, inpainting", [])]


def evaluate(vp, disparity):
    return subprocess.run([str(vp), "eval", "--disparity", str(disparity), "--gt", str(ALOE / "aloeGT.png")],
                          check=True, capture_output=True, text=True).stdout.strip()


def one_size(build, out, w, h):
    vp = build / "platform/stereovp"
    tag = f"{w}x{h}"
    subprocess.run([str(vp), "run", str(ROOT / "configs/adsw_640x480.yaml"),
                    "--firmware", str(build / "sw/apps/adsw_stereo.elf"),
                    "--load", f"{ALOE / 'aloeL.jpg'}@left:{tag}", "--load", f"{ALOE / 'aloeR.jpg'}@right:{tag}",
                    "--dump", f"left:{tag}:pgm8@{out / f'left_{tag}.pgm'}",
                    "--dump", f"right:{tag}:pgm8@{out / f'right_{tag}.pgm'}",
                    "--dump", f"disparity:{tag}:png8@{out / f'disparity_{tag}.png'}",
                    "--dump", f"disparity:{tag}:jet64@{out / f'disparity_colour_{tag}.png'}",
                    "--report", str(out / f"report_{tag}.json"),
                    "--", "--width", str(w), "--height", str(h), "--frames", "1"],
                   check=True, capture_output=True)
    report = json.loads((out / f"report_{tag}.json").read_text())
    fps = report["pipeline"]["measured"]["fps"]
    print(f"VP adsw_stereo, Aloe {tag}, D = 64: {evaluate(vp, out / f'disparity_{tag}.png')}; "
          f"one frame {fps:.1f} fps at 100 MHz")
    print(f"ablation (frame kernels on the VP's input images, Aloe {tag}):")
    for name, options in STAGES:
        stage = out / f"stage_{tag}_{len(options)}.png"
        subprocess.run([str(build / "tools/stereovp-adsw-reference"), str(out / f"left_{tag}.pgm"),
                        str(out / f"right_{tag}.pgm"), str(stage), *options], check=True, capture_output=True)
        print(f"  {name:40s} {evaluate(vp, stage)}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--out", help="keep the maps and reports here")
    ap.add_argument("--size", action="append", help="WxH (default 385x333 and 640x480)")
    a = ap.parse_args()
    build = Path(a.build)
    out = Path(a.out) if a.out else Path(tempfile.mkdtemp())
    out.mkdir(parents=True, exist_ok=True)
    sizes = [tuple(map(int, s.split("x"))) for s in (a.size or ["385x333", "640x480"])]
    for w, h in sizes:
        one_size(build, out, w, h)
    peers = subprocess.run([str(build / "bench/accuracy_aloe"), *[x for w, h in sizes for x in ("--size", f"{w}x{h}")]],
                           check=True, capture_output=True, text=True).stdout
    print(peers.strip())


if __name__ == "__main__":
    main()
