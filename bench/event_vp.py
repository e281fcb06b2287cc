#!/usr/bin/env python3
"""Event-camera stereo at scale (issue 12): about 1 M input events of the
seed's dynamic random-dot stereogram through the whole VP (DVS source, the
spiking network's model, S2MM into DDR, event_stereo's firmware asleep in WFI)
beside the plain C++ network (bench/event_stereo: the kernel alone, no
SystemC) on the same recording, in one run, as a ratio (docs/PERFORMANCE.md).

usage: bench/event_vp.py [BUILD_DIR] [--seconds S] [--repeat N]

The VP figure is report.json's wall_time.simulation_s (the scene is generated
before the simulation starts, as the plain run generates it before its timer);
the plain figure is event_stereo's "s host" of the network. Best of N runs of
each. The two runs' disparity events are compared word for word.
"""
import argparse
import json
import re
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "configs/events_rds.yaml"
DUMP = "4096x2048"  # the config's 8 MiB events buffer as raw8


def vp_run(build, tmp, seconds):
    report = tmp / "report.json"
    cmd = [str(build / "platform/stereovp"), "run", str(CONFIG), "--firmware", str(build / "sw/apps/event_stereo.elf"),
           "--set", f"components.dvs.duration={seconds}s", "--report", str(report),
           "--dump", f"events:{DUMP}:raw8@{tmp / 'vp.bin'}"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    events = sum(int(n) for n in re.search(r"(\d+) left \+ (\d+) right events", out).groups())
    return json.loads(report.read_text())["wall_time"]["simulation_s"], events


def plain_run(build, tmp, seconds):
    out = subprocess.run([str(build / "bench/event_stereo"), "--scene", "rds", "--seconds", str(seconds),
                          "--write", str(tmp)], check=True, capture_output=True, text=True).stdout
    events = int(re.search(r"(\d+) input events", out).group(1))
    return float(re.search(r"([\d.]+) s host", out).group(1)), events


def words_until_end(data):
    """The bytes of a disparity word stream up to and including its END word."""
    for i in range(0, len(data) - 7, 8):
        w = int.from_bytes(data[i:i + 8], "little")
        if w >> 63 and (w >> 54) & 0xFF == 0:
            return data[:i + 8]
    raise SystemExit("no END word in the stream")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=str(ROOT / "build"))
    ap.add_argument("--seconds", type=float, default=0.42, help="recording length (0.42 s: ~1 M events)")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    build = Path(a.build)
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        vp, plain = [], []
        for _ in range(a.repeat):
            vp_s, vp_events = vp_run(build, tmp, a.seconds)
            plain_s, plain_events = plain_run(build, tmp, a.seconds)
            vp.append(vp_s)
            plain.append(plain_s)
        if vp_events != plain_events:
            raise SystemExit(f"the VP's source sent {vp_events} events, the plain run's recording has {plain_events}")
        # Word for word up to END, whose time differs by design: the block's is the inputs' END
        # (the recording's length), the plain stream's its last output's.
        same = words_until_end((tmp / "vp.bin").read_bytes())[:-8] == (tmp / "rds_net.bin").read_bytes()[:-8]
        best_vp, best_plain = min(vp), min(plain)
        print(f"{vp_events} input events ({a.seconds} s of the RDS), best of {a.repeat}; outputs "
              f"{'identical' if same else 'DIFFER'}")
        print(f"  plain C++ network  {best_plain:7.3f} s  {vp_events / best_plain / 1e6:6.2f} M events/s")
        print(f"  whole VP           {best_vp:7.3f} s  {vp_events / best_vp / 1e6:6.2f} M events/s")
        print(f"  VP / plain         {best_vp / best_plain:7.2f}  (target <= 1.30)")
        if not same:
            raise SystemExit(1)


if __name__ == "__main__":
    main()
