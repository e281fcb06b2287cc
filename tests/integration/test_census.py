"""census_stereo on configs/census_640x480.yaml: the VP's disparity map equals
the frame-level kernels bit for bit; timing figures; image options and bad input."""
import re
import subprocess
from pathlib import Path

import pytest

from conftest import BIN, ROOT
from images import read_pgm8, shifted_pair

CONFIG = "configs/census_640x480.yaml"
REFERENCE = BIN.parent.parent / "tools" / "stereovp-census-reference"
W, H = 96, 64  # a small frame: the blocks take any size up to max_width x max_height
SMALL = ["--width", W, "--height", H, "--frames", 2]


@pytest.fixture
def pair(tmp_path):
    """A textured left image and the right one seen 7 pixels further: disparity 7."""
    return shifted_pair(tmp_path, W, H, 7, seed=5)


def run_small(stereovp, tmp_path, left, right, *extra, argv=()):
    return stereovp("run", CONFIG, "--load", f"{left}@left", "--load", f"{right}@right",
                    "--dump", f"disparity:{W}x{H}:pgm8@{tmp_path / 'disparity.pgm'}", *extra,
                    firmware="census_stereo", argv=SMALL + list(argv))


def reference(tmp_path, pair, *options, tool=REFERENCE):
    """The golden map of a reference tool (tools/*_reference.cpp) on the pair."""
    ref = tmp_path / "reference.pgm"
    subprocess.run([str(tool), str(pair[0]), str(pair[1]), str(ref), *map(str, options)], check=True,
                   capture_output=True)
    return read_pgm8(ref)


def test_disparity_equals_the_frame_kernels_bit_for_bit(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert r.rc == 0, r.err
    assert "census_stereo: PASS" in r.out
    got, want = read_pgm8(tmp_path / "disparity.pgm"), reference(tmp_path, pair, "--delta", 2)
    assert got[:2] == (W, H)
    assert got == want, "VP disparity differs from models/kernels census_pipeline"
    # Most of a textured shift-by-7 pair is found at 7 (left border and invalid pixels aside).
    assert got[2].count(7) > W * H * 0.6


@pytest.mark.parametrize("d, delta", [(20, 1), (4, 3)])
def test_disparity_at_a_runtime_range_equals_the_kernels_at_that_range(stereovp, tmp_path, pair, d, delta):
    # The hardware is synthesised for D = 64; the firmware asks for 0..d at run time.
    r = run_small(stereovp, tmp_path, *pair, argv=["--max-disparity", d, "--delta", delta])
    assert r.rc == 0, r.err
    assert f"--delta {delta} --max-disparity {d} (synthesised max_disparity 64)" in r.out
    got = read_pgm8(tmp_path / "disparity.pgm")
    assert got == reference(tmp_path, pair, "--max-disparity", d, "--delta", delta)
    assert max(got[2]) <= d + 1, "candidates 0..d, invalid d+1"
    if d >= 7:
        assert got[2].count(7) > W * H * 0.5
    else:
        assert got[2].count(7) == 0, "a shift of 7 is out of range"
    blocks = r.report["components"]
    # Timing stays that of the synthesised block.
    assert r.report["pipeline"]["analytic"]["stage_frame_s"] == pytest.approx(W * H / 100e6)
    assert blocks["hamming"]["depth_cycles"] == 64 + 1 + 6 + 2


def test_report_has_block_statistics_and_the_timing_physics(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert r.rc == 0, r.err
    blocks = r.report["components"]
    mean, census, median = blocks["mean_left"], blocks["census_left"], blocks["median"]
    for b in (mean, census, median, blocks["hamming"], blocks["lr_check"]):
        assert b["frames"] == 2 and b["busy_ps"] > 0 and b["width"] == W and b["height"] == H
        assert b["frame_cycles"] == W * H and b["tlast_early"] == 0 and b["tlast_missing"] == 0
    # R = (k-1)/2 rows + R pixels + depth (catalog latency: mean k+3, census k+2).
    assert mean["first_pixel_latency_cycles"] == 1 * W + 1 + 6
    assert census["first_pixel_latency_cycles"] == 3 * W + 3 + 9
    assert mean["first_pixel_latency_ps"] == mean["first_pixel_latency_cycles"] * 10000
    # 6 rows x 8 bits = 48 bits x 640 words: three 1024x18 RAMB18 (gen/resources.json says the same).
    assert census["line_buffers"][0]["rows"] == 6 and census["bram18k"] == 3
    assert mean["bram18k"] == 1
    p = r.report["pipeline"]
    a, m = p["analytic"], p["measured"]
    # Every stage at 100 MHz moves one pixel (or code) per cycle: W x H cycles a frame.
    assert a["stage_frame_s"] == pytest.approx(W * H / 100e6)
    fill = sum(blocks[b]["first_pixel_latency_cycles"]
               for b in ("mean_left", "census_left", "hamming", "lr_check", "median")) / 100e6
    assert a["fill_s"] == pytest.approx(fill)
    assert a["includes_fill"] and not m["overlapped"], "the firmware runs one frame at a time"
    # Never faster than the hardware allows; slower only by the DMA start and the firmware's IRQ work.
    assert a["frame_s"] <= m["frame_s"] < a["frame_s"] + 20e-6
    assert m["steady_state"] and m["frames_counted"] == 1
    kinds = {s["kind"] for s in p["stages"]}
    assert kinds == {"block", "stream", "dma", "port", "memory"}
    assert all(0 < s["utilisation"] <= 1 for s in p["stages"]), p["stages"]
    assert "pipeline 96x64: " in r.err and "fps measured" in r.err


def test_640x480_accelerator_is_about_325_fps(stereovp, tmp_path):
    aloe = Path("/usr/share/doc/opencv-doc/examples/data")
    if not (aloe / "aloeL.jpg").exists():
        pytest.skip("opencv-doc's Aloe images are not installed")
    r = stereovp("run", CONFIG, "--load", f"{aloe / 'aloeL.jpg'}@left:640x480",
                 "--load", f"{aloe / 'aloeR.jpg'}@right:640x480",
                 "--dump", f"disparity:640x480:jet64@{tmp_path / 'disparity.png'}", firmware="census_stereo")
    assert r.rc == 0, r.err
    p = r.report["pipeline"]
    assert p["analytic"]["throughput_fps"] == pytest.approx(100e6 / (640 * 480))  # 325.5, back to back
    # One frame at a time: 3.072 ms + the fill; the system delivers that within 1%.
    assert p["measured"]["fps"] <= p["analytic"]["fps"]
    assert p["measured"]["fps"] == pytest.approx(p["analytic"]["fps"], rel=0.01)
    assert "bottleneck" not in p
    assert (tmp_path / "disparity.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("option, message", [
    (["--load", "no/such.png@left"], "--load no/such.png: cannot read the file as an image"),
    (["--load", "LEFT@lft"], "--load LEFT@lft: no buffer 'lft' in the config (buffers: disparity, left, right)"),
    (["--load", "LEFT@0x7ff1f000"], "no buffer '0x7ff1f000' in the config"),
    (["--load", "LEFT@left:700x480"],
     "--load LEFT@left: the 700x480 image (336000 bytes) does not fit buffer left (307200 bytes); give a smaller :WxH"),
    (["--load", "LEFT@left:64y48"], "--load LEFT@left:64y48: '64y48' is not a size WIDTHxHEIGHT, each 1..65535 (e.g. 640x480)"),
    (["--load", "LEFT"], "--load LEFT: expected FILE@BUFFER[:WxH], e.g. left.png@left:640x480"),
    (["--load", "RAW@left"], "--load RAW@left: a .raw file needs its size, FILE@BUFFER:WxH"),
    (["--load", "RAW@left:96x63"], "--load RAW@left: RAW holds 6144 bytes, not the 96x63 = 6048 bytes of 8-bit raw pixels"),
    (["--dump", "disparity:96x64:tiff@x.tif"],
     "--dump disparity:96x64:tiff@x.tif: unknown format 'tiff' (known: png8, pgm8, raw8, jet, jetN (e.g. jet64), raw16, pgm16)"),
    (["--dump", "disparity:96x64@x.png"], "expected BUFFER:WxH:FORMAT@FILE, e.g. disparity:640x480:png8@disparity.png"),
    (["--dump", "disparity:700x480:png8@x.png"],
     "--dump disparity:700x480: 336000 bytes is more than buffer disparity (307200 bytes) holds"),
    (["--dump", "disp:96x64:png8@x.png"], "--dump disp:96x64: no buffer 'disp' in the config (buffers: disparity, left, right)"),
    (["--dump", "disparity:96x64:png8@no/such/dir/x.png"],
     "--dump no/such/dir/x.png: cannot open for writing: no/such/dir is not a directory"),
    (["--dump", "disparity:96x64:png8@/dev/full"], "--dump /dev/full: write error: No space left on device"),
    # 4 GiB would not fit the 300 KiB buffer: refused before anything is decoded or resized.
    (["--load", "LEFT@left:65535x65535"],
     "--load LEFT@left: the 65535x65535 image (4294836225 bytes) does not fit buffer left (307200 bytes)"),
    (["--load", "LEFT@left:4294967297x1"], "'4294967297x1' is not a size WIDTHxHEIGHT, each 1..65535"),
    (["--load", "configs@left"], "--load configs: cannot read the file as an image: is a directory"),
    (["--load", "/dev/zero@left"], "--load /dev/zero: cannot read the file as an image: is not a regular file"),
    # A DICOM file (OpenCV's GDCM reader aborts the process on a corrupt one) is refused unread.
    (["--load", "DCM@left"], "--load DCM: not a PNG, JPEG, TIFF, BMP, WebP or PNM (P1-P6) file"),
    (["--set", "components.census_left.window=6"],
     "components.census_left.window: '6' must be odd"),
    (["--set", "components.lr_check.max_disparity=255"],
     "components.lr_check.max_disparity: invalid value 256 does not fit 8 output bits"),
    (["--set", "buffers.left.size=1KiB"],
     "--load LEFT@left: the 96x64 image (6144 bytes) does not fit buffer left (1024 bytes); give a smaller :WxH"),
])
def test_bad_image_options_and_parameters_exit_2_with_a_message(stereovp, tmp_path, pair, option, message):
    raw = tmp_path / "left.raw"
    raw.write_bytes(read_pgm8(pair[0])[2])
    dcm = tmp_path / "scan.dcm"
    dcm.write_bytes(bytes(128) + b"DICM" + b"\xff" * 16)
    names = {"LEFT": str(pair[0]), "RAW": str(raw), "DCM": str(dcm)}

    def fill(text):
        for k, v in names.items():
            text = text.replace(k, v)
        return text
    option = [fill(o) for o in option]
    if option[0] == "--set":
        option += ["--load", f"{pair[0]}@left"]
    message = fill(message)
    r = stereovp("run", CONFIG, *option, firmware="census_stereo", report=False)
    assert r.rc == 2, r.err
    assert message in r.err


def test_pgm_and_raw_images_never_load_opencv(stereovp, tmp_path, pair):
    """PGM and raw8 are read and written natively; the OpenCV module is for everything else."""
    raw = tmp_path / "right.raw"
    raw.write_bytes(read_pgm8(pair[1])[2])
    r = stereovp("run", CONFIG, "--load", f"{pair[0]}@left", "--load", f"{raw}@right:{W}x{H}",
                 "--dump", f"disparity:{W}x{H}:pgm8@{tmp_path / 'd.pgm'}",
                 "--dump", f"disparity:{W}x{H}:raw8@{tmp_path / 'd.raw'}",
                 firmware="census_stereo", argv=SMALL, env={"LD_DEBUG": "files"})
    assert r.rc == 0, r.err
    assert "stereovp_opencv" not in r.err and "libopencv" not in r.err
    assert read_pgm8(tmp_path / "d.pgm")[2] == (tmp_path / "d.raw").read_bytes()
    assert read_pgm8(tmp_path / "d.pgm") == reference(tmp_path, pair), "the raw right image is the PGM's pixels"
    png = stereovp("run", CONFIG, "--load", f"{pair[0]}@left", "--load", f"{raw}@right:{W}x{H}",
                   "--dump", f"disparity:{W}x{H}:png8@{tmp_path / 'd.png'}",
                   firmware="census_stereo", argv=SMALL, env={"LD_DEBUG": "files"})
    assert png.rc == 0, png.err
    assert "stereovp_opencv.so" in png.err, "PNG output loads the module"


@pytest.mark.parametrize("argv, message", [
    (["--width", 641], "census_stereo.elf: --width 641 is out of range 1..640"),
    (["--max-disparity", 65], "census_stereo.elf: --max-disparity 65 is out of range 0..64"),
    (["--delta", 0], "census_stereo.elf: --delta 0 is out of range 1..255"),
])
def test_bad_arguments_print_the_usage_and_exit_2(stereovp, argv, message):
    r = stereovp("run", CONFIG, firmware="census_stereo", argv=argv)
    assert r.rc == 2
    assert message in r.out
    assert "usage: census_stereo.elf [--width N] [--height N] [--frames N] [--delta N] [--max-disparity N]" in r.out
    assert "frame 0" not in r.out


def test_an_image_of_another_size_is_flagged(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert (f"stereovp: note: --load {pair[0]} is 96x64, not the HLS blocks' largest frame 640x480: run the "
            "firmware at 96x64, or add :640x480 to resize") in r.err


def test_eval_subcommand_prints_bad_pixels_and_density(stereovp, tmp_path, pair):
    r = run_small(stereovp, tmp_path, *pair)
    assert r.rc == 0, r.err
    e = stereovp("eval", "--disparity", tmp_path / "disparity.pgm", "--gt", tmp_path / "disparity.pgm",
                 "--invalid", "65", report=False)
    assert e.rc == 0, e.err
    # Against itself only the invalid (D+1) pixels are bad: bad-1 = bad-2 = 100 - density.
    m = re.match(r"bad-1 +([\d.]+)%  bad-2 +([\d.]+)%  density +([\d.]+)%", e.out)
    assert m, e.out
    bad1, bad2, density = map(float, m.groups())
    assert bad1 == bad2 and bad1 + density == pytest.approx(100, abs=0.02)
    bad = stereovp("eval", "--disparity", tmp_path / "missing.png", "--gt", tmp_path / "disparity.pgm", report=False)
    assert bad.rc == 2 and "cannot read" in bad.err


def test_a_slower_block_sets_the_frame_time_and_back_pressures_upstream(stereovp, tmp_path, pair):
    # 13 Hamming units for 65 candidates: II 5 (the validator requires ii >= 65/13).
    r = run_small(stereovp, tmp_path, *pair, "--set", "components.hamming.parallel_units=13",
                  "--set", "components.hamming.ii=5")
    assert r.rc == 0, r.err
    p, blocks = r.report["pipeline"], r.report["components"]
    assert p["analytic"]["stage_frame_s"] == pytest.approx(W * H * 5 / 100e6)
    assert p["analytic"]["bound_by"] == "hamming" and p["critical_stage"] == "hamming"
    assert p["measured"]["frame_s"] == pytest.approx(p["analytic"]["frame_s"], rel=0.02)
    frame_ps = 2 * W * H * 10000  # two frames at II 1
    assert blocks["census_left"]["stall_out_ps"] > frame_ps, "upstream waits for the slow block"
    # Its input stall is only the wait for the DMAs to start, not the back-pressure.
    assert blocks["census_left"]["stall_in_ps"] < blocks["census_left"]["stall_out_ps"] / 4
    assert blocks["lr_check"]["stall_in_ps"] > frame_ps, "downstream starves"


@pytest.mark.parametrize("clock_mhz", [25, 5])
def test_a_slow_dma_stream_sets_the_rate_and_is_named(stereovp, tmp_path, clock_mhz):
    # The DMAs' 8-bit streams at f carry f bytes/s: 640 x 480 bytes a frame take 307200 / f.
    clock = f"{clock_mhz}MHz"
    r = stereovp("run", CONFIG, "--set", f"components.dma_left.clock={clock}",
                 "--set", f"components.dma_right.clock={clock}", firmware="census_stereo")
    assert r.rc == 0, r.err
    p = r.report["pipeline"]
    stream_s = 640 * 480 / (clock_mhz * 1e6)
    assert p["analytic"]["stage_frame_s"] == pytest.approx(stream_s)
    assert "dma_" in p["analytic"]["bound_by"] and "m_axis_mm2s" in p["analytic"]["bound_by"]
    # One frame at a time: the stream's time plus the fill, whose look-ahead pixels also
    # cross the slow links; the system delivers that within 1%.
    assert p["measured"]["fps"] <= p["analytic"]["fps"]
    assert p["measured"]["frame_s"] == pytest.approx(p["analytic"]["frame_s"], rel=0.01)
    assert p["critical_stage"] == p["analytic"]["bound_by"]
    for name, s in r.report["streams"].items():  # no link ever beats its width x clock
        assert s["bytes"] / (s["width_bits"] / 8) / s["clock_hz"] <= r.report["sim_time_s"] + 1e-12, name


@pytest.mark.parametrize("sets", [["components.mean_left.ii=5"],
                                  ["components.hamming.ii=5", "components.hamming.parallel_units=13"],
                                  ["components.median.ii=5"]], ids=["first", "middle", "last"])
def test_a_slow_block_anywhere_in_the_chain_is_never_beaten(stereovp, sets):
    # A block at II 5 takes W x H x 5 cycles; upstream look-ahead fills before it and the
    # rest drains after it: the delivered rate is at or below the bound, within 1%.
    r = stereovp("run", CONFIG, *[a for s in sets for a in ("--set", s)], firmware="census_stereo")
    assert r.rc == 0, r.err
    p = r.report["pipeline"]
    assert p["analytic"]["stage_frame_s"] == pytest.approx(640 * 480 * 5 / 100e6)
    assert p["measured"]["fps"] <= p["analytic"]["fps"]
    assert p["measured"]["fps"] == pytest.approx(p["analytic"]["fps"], rel=0.01)


@pytest.mark.parametrize("efficiency", [0.005, 0.011])
def test_a_slow_ddr_bounds_the_rate_on_its_own_and_is_named(stereovp, efficiency):
    # 2400 MT/s x 8 bytes x efficiency serves a frame's two 307200-byte reads and its write.
    r = stereovp("run", CONFIG, "--set", f"components.ddr.efficiency={efficiency}", firmware="census_stereo")
    assert r.rc == 0, r.err
    p = r.report["pipeline"]
    ddr_s = 3 * 640 * 480 / (2400e6 * 8 * efficiency)
    assert p["analytic"]["bound_by"] == "ddr" and p["critical_stage"] == "ddr"
    assert p["analytic"]["frame_s"] == pytest.approx(ddr_s) and not p["analytic"]["includes_fill"]
    assert p["measured"]["fps"] <= p["analytic"]["fps"]
    assert all(s["utilisation"] <= 1 for s in p["stages"]), p["stages"]
    if p["below_bound"] > 0.01:
        assert p["bottleneck"] == "ddr" and "bottleneck ddr" in r.err, r.err


def test_a_frame_larger_than_a_block_is_refused_with_a_warning_and_a_deadlock_report(stereovp, tmp_path, pair):
    # mean_left's line buffers hold 64 pixels; the firmware asks for 96.
    r = run_small(stereovp, tmp_path, *pair, "--set", "components.mean_left.max_width=64", "--max-time", "5ms")
    assert r.rc in (124, 125), r.err
    assert ("mean_left refused ap_start at" in r.err and "WIDTH 96 x HEIGHT 64 is outside 1..64 x 1..480"
            in r.err), r.err
    assert "blocked when the run stopped:" in r.err
    assert "dma_left: mm2s: blocked writing stream dma_left.m_axis_mm2s->mean_left.s_axis" in r.err
    assert "fps measured" not in r.err
    assert r.report["pipeline"]["frames"] == 0 and "measured" not in r.report["pipeline"]
    assert any("mean_left refused" in w for w in r.report["warnings"])
    assert any(b.startswith("dma_left: mm2s: blocked writing") for b in r.report["blocked"])


def test_no_pipeline_line_when_the_firmware_runs_none(stereovp):
    r = stereovp("run", CONFIG, firmware="hello")
    assert r.rc == 0, r.err
    assert "pipeline" not in r.err and r.report["pipeline"]["frames"] == 0


def test_runs_are_deterministic(stereovp, tmp_path, pair):
    def strip(report):
        report.pop("wall_time")
        report.pop("cpu_time_s")  # a host measurement, like the wall time
        report["cpu"].pop("mips")
        return report
    first = run_small(stereovp, tmp_path, *pair)
    image = (tmp_path / "disparity.pgm").read_bytes()
    second = run_small(stereovp, tmp_path, *pair)
    assert first.rc == second.rc == 0
    assert (tmp_path / "disparity.pgm").read_bytes() == image
    assert strip(first.report) == strip(second.report)


def test_an_image_over_opencvs_pixel_limit_is_bad_input(stereovp, tmp_path):
    # A PNG header claiming 40000 x 40000 (1.6 G pixels, over OpenCV's 2^30 limit).
    import struct
    import zlib

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    png = tmp_path / "huge.png"
    png.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 40000, 40000, 8, 0, 0, 0, 0)) +
                    chunk(b"IDAT", zlib.compress(b"\0" * 100)) + chunk(b"IEND", b""))
    r = stereovp("run", CONFIG, "--load", f"{png}@left", firmware="census_stereo", report=False)
    assert r.rc == 2
    assert f"--load {png}: cannot read the file as an image (OpenCV: pixels <= CV_IO_MAX_IMAGE_PIXELS)" in r.err
