"""RTL in the loop: census_stereo on configs/census_640x480.yaml with every
block's `implementation` set to rtl (its Verilated generated RTL, models/rtl)
against the same config on the TLM models: the same disparity map byte for
byte, the same per-block spans and the same pipeline frame time, to the
cycle rounding derived below; a parameter set no built model has stops with
exit 2."""

import pytest

from conftest import BIN
from images import shifted_pair

CONFIG = "configs/census_640x480.yaml"
BLOCKS = ["mean_left", "mean_right", "census_left", "census_right", "hamming", "lr_check", "median"]
RTL = [a for b in BLOCKS for a in ("--set", f"components.{b}.implementation=rtl")]
W, H = 48, 24  # small: 1152 pixels keep seven cycle-driven blocks to about a second
PERIOD_PS = 10_000  # every block at 100 MHz
DEPTH = 16  # beats of every stream's FIFO in the config
# Three frames: the pipeline's frame is then start to start (platform/pipeline_report.cpp), as in the demo.
FRAMES = 3


@pytest.fixture
def pair(tmp_path):
    """A textured pair, the right image shifted by 5 pixels."""
    return shifted_pair(tmp_path, W, H, 5, seed=11)


def run(stereovp, tmp_path, pair, tag, *sets, frames=1):
    out = tmp_path / f"disparity_{tag}.raw"
    r = stereovp("run", CONFIG, *sets, "--load", f"{pair[0]}@left", "--load", f"{pair[1]}@right",
                 "--dump", f"disparity:{W}x{H}:raw8@{out}", firmware="census_stereo",
                 argv=["--width", W, "--height", H, "--frames", frames])
    return r, out


def skip_without_rtl(r):
    if r.rc == 2 and "this build has no RTL models" in r.err:
        pytest.skip("this stereovp was built without Verilator: no RTL models")


def cycles(ps):
    return ps / PERIOD_PS


def test_rtl_pipeline_gives_the_tlm_disparity_map_and_frame_time(stereovp, tmp_path, pair):
    tlm, tlm_map = run(stereovp, tmp_path, pair, "tlm", frames=FRAMES)
    assert tlm.rc == 0, tlm.err
    rtl, rtl_map = run(stereovp, tmp_path, pair, "rtl", *RTL, frames=FRAMES)
    skip_without_rtl(rtl)
    assert rtl.rc == 0, rtl.err
    assert "census_stereo: PASS" in rtl.out, "the firmware's own check against its reference"
    assert rtl_map.read_bytes() == tlm_map.read_bytes()
    t, r = tlm.report["components"], rtl.report["components"]
    for b in BLOCKS:
        assert r[b]["implementation"] == "rtl" and "implementation" not in t[b]
        assert r[b]["frames"] == t[b]["frames"] == FRAMES
        # Every edge of the frame ran on the RTL: at least one per pixel on each block.
        assert r[b]["rtl_edges"] >= FRAMES * W * H
    # Per block and frame, first input beat to last output beat: W x H beats, then
    # lag + depth edges after the last input on both (lag = R x W + R for a k x k
    # window, R = (k-1)/2, the look-ahead tests/rtl measure on the RTL; 0 for the
    # row blocks). The RTL takes a beat at the clock edge after it has crossed its
    # link, so each of the two ends may round up by under a cycle: within 1.
    # One difference the analysis predicts: hamming takes left and right codes in
    # lockstep, and the right image arrives `skew` cycles after the left, so on the
    # RTL the earlier census fills its 16-beat FIFO and stalls skew - 16 cycles; the
    # TLM's FIFO admits a whole line into an empty FIFO (models/stream/axi_stream.h)
    # and does not stall it. That stall stays off the frame time: the later side sets it.
    join = {"census_left": "census_right", "census_right": "census_left"}
    for b in BLOCKS:
        assert t[b]["lag_rows"] == t[b]["lag_pixels"] == (t[b]["window"] - 1) // 2
        for i, ((_, ti, td), (_, ri, rd)) in enumerate(zip(t[b]["frame_log_ps"], r[b]["frame_log_ps"])):
            stall = 0
            if b in join:
                skew = cycles(r[join[b]]["frame_log_ps"][i][1] - ri)
                stall = max(0, skew - DEPTH)
            assert abs(cycles((rd - ri) - (td - ti)) - stall) <= 1, (b, i, td - ti, rd - ri, stall)
    # The pipeline: every frame's last output beat (the median's) at the same edge;
    # its first ap_start later on the RTL, which runs each AXI4-Lite handshake's 2-3
    # edges on its own clock, ahead of the bus, so the firmware's four set-up writes
    # per block start it up to 12 edges later (+1: the rounding to its edge).
    for (_, _, td), (_, _, rd) in zip(t["median"]["frame_log_ps"], r["median"]["frame_log_ps"]):
        assert abs(cycles(rd - td)) <= 1, (td, rd)
    for i in range(FRAMES):
        ts = min(t[b]["frame_log_ps"][i][0] for b in BLOCKS)
        rs = min(r[b]["frame_log_ps"][i][0] for b in BLOCKS)
        assert 0 <= cycles(rs - ts) <= 12 + 1, (i, ts, rs)
    # The frame time, start to start: the same set-up writes every frame, so the
    # start skew cancels; what is left is each start's rounding to the RTL's edge,
    # under a cycle.
    tm, rm = tlm.report["pipeline"]["measured"], rtl.report["pipeline"]["measured"]
    assert tm["start_to_start"] and rm["start_to_start"]
    assert abs(rm["frame_s"] - tm["frame_s"]) <= PERIOD_PS * 1e-12, (tm["frame_s"], rm["frame_s"])
    # Never faster than the hardware allows: W x H pixels plus the catalog fill.
    assert rm["frame_s"] >= rtl.report["pipeline"]["analytic"]["frame_s"]


def test_rtl_without_a_model_of_those_parameters_stops_with_exit_2(stereovp, tmp_path, pair):
    r, _ = run(stereovp, tmp_path, pair, "bad", "--set", "components.median.implementation=rtl",
               "--set", "components.median.max_width=320")
    skip_without_rtl(r)
    assert r.rc == 2
    assert "components.median.implementation: rtl: this build has no Verilated median_filter with" in r.err
    assert "MAX_WIDTH=320" in r.err
    assert "census_640x480.median: " in r.err and "MAX_WIDTH=640" in r.err, "the models it has"
    assert "-DSTEREOVP_RTL_CONFIGS=" in r.err
    assert "Traceback" not in r.err and "internal error" not in r.err
