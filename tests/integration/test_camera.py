"""crossb_camera on configs/crossb_camera_640x480.yaml: Design B fed by two
cameras through cross-clock FIFOs, S2MM only. The camera-fed disparity map
equals the frame-level kernels bit for bit, the sustained rate is the cameras'
frame rate, the FIFO depth below which pixels are lost is the analytic one
(pixel clock, PL clock, blanking and the synchronisers), a loss is counted in
the registers, the report and the trace, and bad camera keys exit 2."""

import json
import math

import pytest

from conftest import BIN
from images import read_pgm8, shifted_pair
from test_census import reference

CONFIG = "configs/crossb_camera_640x480.yaml"
REFERENCE = BIN.parent.parent / "tools" / "stereovp-crossb-reference"
W, H = 96, 64
SHIFT = 7
CAMERAS = ("cam_left", "cam_right")


@pytest.fixture
def pair(tmp_path):
    return shifted_pair(tmp_path, W, H, SHIFT, seed=5)


def camera_keys(pair, **keys):
    """--set options giving both cameras the pair, the W x H sensor and `keys`."""
    out = []
    for cam, image in zip(CAMERAS, pair):
        for key, value in {"frames": image, "width": W, "height": H, **keys}.items():
            out += ["--set", f"components.{cam}.{key}={value}"]
    return out


def run_cameras(stereovp, tmp_path, pair, frames=3, options=(), trace=None):
    extra = ["--trace", str(trace)] if trace else []
    return stereovp("run", CONFIG, *camera_keys(pair), *options, *extra,
                    "--dump", f"disparity:{W}x{H}:pgm8@{tmp_path / 'disparity.pgm'}",
                    firmware="crossb_camera", argv=["--width", W, "--height", H, "--frames", frames])


def test_camera_fed_design_b_matches_the_kernels_at_the_camera_rate(stereovp, tmp_path, pair):
    r = run_cameras(stereovp, tmp_path, pair)
    assert r.rc == 0, r.out + r.err
    assert "crossb_camera: PASS" in r.out
    assert read_pgm8(tmp_path / "disparity.pgm") == reference(tmp_path, pair, tool=REFERENCE)
    for cam in CAMERAS:
        c = r.report["components"][cam]
        assert c["fifo"]["pixels_lost"] == 0
        # A reader faster than the camera takes each pixel once it is visible, so
        # the writer sees the pixels of one pointer round trip in use.
        assert c["fifo"]["max_fill"] == math.ceil(round_trip_ps(20e6, 100e6) / 50000)
        assert c["frames_sent"] >= 3
        # The config's 30 fps is below the raster's 20 MHz / ((96 + 160) x (64 + 45)).
        assert c["frame_period_ps"] == pytest.approx(1e12 / 30, abs=1)
    p = r.report["pipeline"]
    # Frames start to start: the cameras' period, which also bounds the pipeline.
    assert p["measured"]["fps"] == pytest.approx(30, rel=1e-4)
    assert p["analytic"]["bound_by"] in CAMERAS and p["analytic"]["fps"] == pytest.approx(30, rel=1e-9)
    assert "lost_pixels" not in p
    assert "30.0 fps sustained" in r.out


# 125 MHz cameras into the 100 MHz pre-processing at ii 1, back to back; the
# blanking lets the matcher (ii 5 at 96 pixels: 4.8 us a line) keep up with the
# lines (696 clocks: 5.6 us), so the pre-processing is ready for every line.
FAST = {"clock": "125MHz", "h_blank": 600, "v_blank": 60, "frame_rate": 0}


def round_trip_ps(f_pix, f_pl, sync=2):
    """From a pixel's write to the writer seeing its word free again, when it is
    read as soon as it is visible: the Gray pointers through both synchronisers
    (stereovp_axis_async_fifo: pointer register, sync flops, flag register, and
    the output register on the read side): (sync + 2) w + (sync + 3) r."""
    return (sync + 2) * 1e12 / f_pix + (sync + 3) * 1e12 / f_pl


def analytic_min_depth(f_pix, f_pl, width, sync=2):
    """Smallest FIFO that loses nothing when a reader taking one pixel per PL
    clock is ready at each line's start: before pixel k the writer sees
    k - #{j : s + j r <= k w} words in use, s being the pointers' round trip.
    The need grows with k: pixel W-1's, about W x (1 - f_pl / f_pix) plus that
    round trip."""
    w, r = 1e12 / f_pix, 1e12 / f_pl
    s = round_trip_ps(f_pix, f_pl, sync)
    freed = max(0, math.floor(((width - 1) * w - s) / r) + 1)
    return width - freed


def run_fast(stereovp, tmp_path, pair, depth, trace=None):
    options = [o for k, v in FAST.items() for cam in CAMERAS for o in ("--set", f"components.{cam}.{k}={v}")]
    options += ["--set", f"streams[0].depth={depth}", "--set", f"streams[1].depth={depth}"]
    return run_cameras(stereovp, tmp_path, pair, frames=2, options=options, trace=trace)


def test_fifo_below_the_analytic_depth_loses_pixels(stereovp, tmp_path, pair):
    need = analytic_min_depth(125e6, 100e6, W)
    assert W * (1 - 100 / 125) <= need <= W * (1 - 100 / 125) + 10
    r = run_fast(stereovp, tmp_path, pair, need)
    assert r.rc == 0, r.out + r.err
    for cam in CAMERAS:
        fifo = r.report["components"][cam]["fifo"]
        assert (fifo["pixels_lost"], fifo["max_fill"], fifo["depth"]) == (0, need, need)
    trace = tmp_path / "trace.json"
    r = run_fast(stereovp, tmp_path, pair, need - 1, trace=trace)
    assert r.rc == 1, r.out + r.err
    assert "FAIL: pixels lost" in r.out
    events = json.loads(trace.read_text())["traceEvents"]
    pids = {e["args"]["name"]: e["pid"] for e in events if e.get("ph") == "M" and e.get("name") == "process_name"}
    lost = {}
    for cam in CAMERAS:
        lost[cam] = r.report["components"][cam]["fifo"]["pixels_lost"]
        assert f"{cam} LOST {lost[cam]} pixels" in r.err
        samples = sorted((e["ts"], e["args"]["value"]) for e in events
                         if e.get("ph") == "C" and e.get("name") == "lost pixels" and e["pid"] == pids[cam])
        first = min(e["ts"] + e["dur"] for e in events
                    if e.get("ph") == "X" and e.get("name") == "frame" and e["pid"] == pids[cam])
        # One word short: the last pixel of every line of the first frame finds the
        # FIFO full, its TLAST too, so the blocks read on into the next frame and
        # lose more there (what that costs is not analysed here).
        assert max(v for ts, v in samples if ts <= first) == H
        assert samples[-1][1] == lost[cam] > H
    assert r.report["pipeline"]["lost_pixels"] == lost


@pytest.mark.parametrize("option, message", [
    (["--set", "components.cam_left.frames=/nonexistent/left.png"], "components.cam_left.frames: /nonexistent/left.png"),
    (["--set", "components.cam_left.frame_rate=60"], "frame rate 60"),
    (["--set", "components.cam_left.h_blank=-1"], "components.cam_left.h_blank"),
])
def test_bad_camera_keys_exit_2(stereovp, option, message):
    r = stereovp("run", CONFIG, *option, firmware="crossb_camera", report=False)
    assert r.rc == 2, r.err
    assert message in r.err
