"""RTL in the loop: census_stereo on configs/census_640x480.yaml with every
block's `implementation` set to rtl (its Verilated generated RTL, models/rtl)
against the same config on the TLM models: the same disparity map byte for
byte, and frame times that differ by the TLM's line granularity (bounded
below); a parameter set no built model has stops with exit 2."""
import random

import pytest

from conftest import BIN

CONFIG = "configs/census_640x480.yaml"
BLOCKS = ["mean_left", "mean_right", "census_left", "census_right", "hamming", "lr_check", "median"]
# The longest chain from a DMA to the S2MM: mean, census, hamming, lr_check, median.
CHAIN = ["mean_left", "census_left", "hamming", "lr_check", "median"]
RTL = [a for b in BLOCKS for a in ("--set", f"components.{b}.implementation=rtl")]
W, H = 48, 24  # small: 1152 pixels keep seven cycle-driven blocks to about a second
PERIOD_PS = 10_000  # every block at 100 MHz


def write_pgm(path, w, h, pixels):
    path.write_bytes(b"P5\n%d %d\n255\n" % (w, h) + bytes(pixels))


@pytest.fixture
def pair(tmp_path):
    """A textured pair, the right image shifted by 5 pixels."""
    rng = random.Random(11)
    left = [rng.randrange(256) for _ in range(W * H)]
    right = [left[y * W + min(W - 1, x + 5)] for y in range(H) for x in range(W)]
    write_pgm(tmp_path / "left.pgm", W, H, left)
    write_pgm(tmp_path / "right.pgm", W, H, right)
    return tmp_path / "left.pgm", tmp_path / "right.pgm"


def run(stereovp, tmp_path, pair, tag, *sets, frames=1):
    out = tmp_path / f"disparity_{tag}.raw"
    r = stereovp("run", CONFIG, *sets, "--load", f"{pair[0]}@left", "--load", f"{pair[1]}@right",
                 "--dump", f"disparity:{W}x{H}:raw8@{out}", firmware="census_stereo",
                 argv=["--width", W, "--height", H, "--frames", frames])
    return r, out


def skip_without_rtl(r):
    if r.rc == 2 and "this build has no RTL models" in r.err:
        pytest.skip("this stereovp was built without Verilator: no RTL models")


def test_rtl_pipeline_gives_the_tlm_disparity_map_and_frame_time(stereovp, tmp_path, pair):
    tlm, tlm_map = run(stereovp, tmp_path, pair, "tlm", frames=2)
    assert tlm.rc == 0, tlm.err
    rtl, rtl_map = run(stereovp, tmp_path, pair, "rtl", *RTL, frames=2)
    skip_without_rtl(rtl)
    assert rtl.rc == 0, rtl.err
    assert "census_stereo: PASS" in rtl.out, "the firmware's own check against its reference"
    assert rtl_map.read_bytes() == tlm_map.read_bytes()
    t, r = tlm.report["components"], rtl.report["components"]
    for b in BLOCKS:
        assert r[b]["implementation"] == "rtl" and "implementation" not in t[b]
        assert r[b]["frames"] == t[b]["frames"] == 2
        # Every edge of the frame ran on the RTL: at least one per pixel on each block.
        assert r[b]["rtl_edges"] >= 2 * W * H
    # The frame times are NOT equal, and the test says by how much. The RTL's
    # window blocks are exactly as the catalog says: W x H input beats, then the
    # last output lag + LATENCY edges after the last input (lag = R x W + R,
    # R = lag_rows; tests/rtl measures the first output at that latency). The TLM
    # timing model moves whole lines between blocks, and a window block's line
    # reaches the next block only once complete, so its first-input-to-done span
    # is longer by up to R lines: per block, 0 <= TLM - RTL <= R x W edges
    # (measured: exactly R x W for the 3x3 mean and median, <= 3 x W for the 7x7
    # census, 0 for the row blocks hamming and lr_check).
    slack_ps = 2 * PERIOD_PS  # the RTL's AP_DONE edge against the TLM's last-pixel time
    for b in BLOCKS:
        rows = t[b]["lag_rows"]
        for (_, ti, td), (_, ri, rd) in zip(t[b]["frame_log_ps"], r[b]["frame_log_ps"]):
            longer = (td - ti) - (rd - ri)
            assert -slack_ps <= longer <= rows * W * PERIOD_PS + slack_ps, (b, td - ti, rd - ri)
    # The pipeline's frame (first ap_start to the median's last beat): shorter on
    # the RTL by at most the R x W lines of the chain's window blocks (mean 1,
    # census 3, median 1: 5 lines), plus the start skew: the RTL runs each
    # AXI4-Lite handshake's 2-3 edges on its own clock, ahead of the bus, so
    # the firmware's four set-up writes per block start it up to 12 edges later.
    chain_rows = sum(t[b]["lag_rows"] for b in CHAIN)
    tf, rf = tlm.report["pipeline"]["measured"]["frame_s"], rtl.report["pipeline"]["measured"]["frame_s"]
    assert 0 <= tf - rf <= (chain_rows * W + 12 + 2) * PERIOD_PS * 1e-12, (tf, rf)
    # Never faster than the hardware allows: W x H pixels plus the catalog fill.
    assert rf >= rtl.report["pipeline"]["analytic"]["frame_s"]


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
