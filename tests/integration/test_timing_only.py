"""--timing-only: the census and XfOpenCV runs report the same timing, traffic
and handshakes as the full runs (everything but wall time), and --dump is
refused (no block computed an image)."""
import pytest

from test_xf_stereo import BM, SGBM, SMALL_BM, SMALL_SGBM, H, W, calibrate, pair  # noqa: F401 (pair: a fixture)


def without_wall_time(report):
    """The report less what depends on the host (wall and CPU time, MIPS) and the mode itself."""
    if isinstance(report, dict):
        return {k: without_wall_time(v) for k, v in report.items() if k not in ("wall_time", "cpu_time_s", "mips", "timing_only")}
    if isinstance(report, list):
        return [without_wall_time(v) for v in report]
    return report


def both_modes(stereovp, *args, **kwargs):
    full = stereovp(*args, **kwargs)
    fast = stereovp(*args, "--timing-only", **kwargs)
    for r in (full, fast):
        assert r.rc == 0, r.out + r.err
    assert full.report["timing_only"] is False and fast.report["timing_only"] is True
    assert "the blocks computed no pixels" in fast.err
    return full, fast


def test_census_frames_take_the_same_time(stereovp, tmp_path):
    full, fast = both_modes(stereovp, "run", "configs/census_640x480.yaml", "--set", "components.ddr.efficiency=0.4",
                            firmware="census_stereo", argv=["--frames", 3])
    assert full.report["pipeline"]["measured"]["frames"] == 3
    assert without_wall_time(fast.report) == without_wall_time(full.report)
    assert fast.out == full.out  # the firmware's frame times, to the microsecond


@pytest.mark.parametrize("config", [BM, SGBM])
def test_xf_rectification_and_matching_take_the_same_time(stereovp, tmp_path, pair, config):
    calib = tmp_path / "identity.bin"
    calibrate(stereovp, "--identity", f"{W}x{H}", "--params", calib)
    algo = "bm" if config == BM else "sgbm"
    args = ["run", config, *(SMALL_BM if algo == "bm" else SMALL_SGBM), "--load", f"{calib}@calib",
            "--load", f"{pair[0]}@left", "--load", f"{pair[1]}@right"]
    full, fast = both_modes(stereovp, *args, firmware=f"xf_stereo_{algo}",
                            argv=["--algo", algo, "--width", W, "--height", H, "--frames", 2])
    assert without_wall_time(fast.report) == without_wall_time(full.report)


def test_dump_is_refused(stereovp, tmp_path, pair):
    out = tmp_path / "disparity.pgm"
    r = stereovp("run", "configs/census_640x480.yaml", "--load", f"{pair[0]}@left:640x480",
                 "--load", f"{pair[1]}@right:640x480", "--dump", f"disparity:640x480:pgm8@{out}",
                 "--timing-only", firmware="census_stereo", argv=["--frames", 1])
    assert r.rc == 2
    assert "--timing-only computes no pixels, so there is no image to dump" in r.err
    assert not out.exists()
