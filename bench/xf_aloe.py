#!/usr/bin/env python3
"""The thesis system on full-size Aloe (1282x1110, opencv-doc; rectified
already: an identity calibration) with 256 disparities, StereoBM and
SemiGlobalBM, run on the VP; the VP's disparity map is scored with the one
metric (tools/eval: bad-1, bad-2, density, within-10) beside OpenCV's
StereoBM / StereoSGBM on the same pair (README, docs/FIDELITY.md).

usage: bench/xf_aloe.py [BUILD_DIR] [--p1 P --p2 P]
The blocks are re-synthesised for 256 disparities by --set (ndisp 256,
parallel_units 128); the firmware runs one frame.
"""
import argparse
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALOE = Path("/usr/share/doc/opencv-doc/examples/data")
W, H, NDISP, PU = 1282, 1110, 256, 128


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--p1", type=int, default=20)
    ap.add_argument("--p2", type=int, default=40)
    a = ap.parse_args()
    build = Path(a.build)
    vp = build / "platform/stereovp"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        subprocess.run([str(vp), "calibrate", "--identity", f"{W}x{H}", "--params", str(tmp / "identity.bin")],
                       check=True, capture_output=True)
        for algo, inst, fmt in (("bm", "bm", "pgm16"), ("sgbm", "sgbm", "pgm8")):
            disparity = tmp / f"{algo}.pgm"
            argv = ["--algo", algo, "--frames", "1"] + (["--p1", str(a.p1), "--p2", str(a.p2)] if algo == "sgbm" else [])
            out = subprocess.run(
                [str(vp), "run", str(ROOT / f"configs/zu9eg_xf_{algo}_1080p.yaml"),
                 "--firmware", str(build / f"sw/apps/xf_stereo_{algo}.elf"),
                 "--set", f"components.{inst}.ndisp={NDISP}", "--set", f"components.{inst}.parallel_units={PU}",
                 "--load", f"{tmp / 'identity.bin'}@calib",
                 "--load", f"{ALOE / 'aloeL.jpg'}@left", "--load", f"{ALOE / 'aloeR.jpg'}@right",
                 "--dump", f"rect_l0:{W}x{H}:png8@{tmp / 'l.png'}", "--dump", f"rect_r0:{W}x{H}:png8@{tmp / 'r.png'}",
                 "--dump", f"disparity:{W}x{H}:{fmt}@{disparity}", "--max-time", "60s",
                 "--", *argv], check=True, capture_output=True, text=True).stdout
            frame = [line for line in out.splitlines() if "frame 0:" in line]
            print(f"{algo}: {frame[0] if frame else out.strip()}")
            peer = subprocess.run(
                [str(build / "bench/xf_peer"), str(tmp / "l.png"), str(tmp / "r.png"), "--algo", algo,
                 "--ndisp", str(NDISP), "--p1", str(a.p1), "--p2", str(a.p2), "--gt", str(ALOE / "aloeGT.png"),
                 "--vp", str(disparity)], check=True, capture_output=True, text=True).stdout
            print(peer.strip())


if __name__ == "__main__":
    main()
