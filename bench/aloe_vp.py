#!/usr/bin/env python3
"""Accuracy of the census pipeline run on the VP (census_stereo firmware with
`-- --width 385 --height 333 --frames 1 --delta 2`, configs/census_640x480.yaml)
on Middlebury Aloe at 385x333 (x0.3, where D = 64 covers every disparity), with
`stereovp eval`, beside OpenCV StereoBM/SGBM and the kernels on the same images
in the same run (bench/accuracy_aloe).

usage: bench/aloe_vp.py [BUILD_DIR] [--out DIR]
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")
W, H = 385, 333


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--out", help="keep disparity.png and report.json here")
    a = ap.parse_args()
    build = Path(a.build)
    out = Path(a.out) if a.out else Path(tempfile.mkdtemp())
    out.mkdir(parents=True, exist_ok=True)
    vp = build / "platform/stereovp"
    subprocess.run([str(vp), "run", str(ROOT / "configs/census_640x480.yaml"),
                    "--firmware", str(build / "sw/apps/census_stereo.elf"),
                    "--load", f"{ALOE / 'aloeL.jpg'}@left:{W}x{H}",
                    "--load", f"{ALOE / 'aloeR.jpg'}@right:{W}x{H}",
                    "--dump", f"disparity:{W}x{H}:png8@{out / 'disparity.png'}",
                    "--dump", f"disparity:{W}x{H}:jet64@{out / 'disparity_colour.png'}",
                    "--report", str(out / "report.json"),
                    "--", "--width", str(W), "--height", str(H), "--frames", "1", "--delta", "2"],
                   check=True, capture_output=True)
    ev = subprocess.run([str(vp), "eval", "--disparity", str(out / "disparity.png"),
                         "--gt", str(ALOE / "aloeGT.png"), "--invalid", "65"],
                        check=True, capture_output=True, text=True).stdout.strip()
    fps = json.loads((out / "report.json").read_text())["pipeline"]["measured"]["fps"]
    peers = subprocess.run([str(build / "bench/accuracy_aloe"), "--size", f"{W}x{H}"],
                           check=True, capture_output=True, text=True).stdout
    print(f"VP census_stereo (delta 2), Aloe {W}x{H}: {ev}; one frame {fps:.0f} fps at 100 MHz")
    print(peers.strip())


if __name__ == "__main__":
    main()
