"""`stereovp sweep` on the census pipeline (small frames, few points): rows,
invalid points, figures against the timing analysis, resume, determinism, and
the same table from a Dask LocalCluster on loopback."""
import csv
import json
import os

import pytest

from conftest import stereovp

W, H, FRAMES = 64, 32, 3
SPEC = f"""
base: {{base}}
firmware: {{firmware}}
args: [--width, {W}, --height, {H}, --frames, {FRAMES}]
max_time: 100ms
parameters:
  clock: {{set: "components.*.clock", values: [100MHz, 200MHz]}}
  pu: {{set: components.hamming.parallel_units, values: [65, 13, 7]}}
derived:
  hamming_ii: {{set: components.hamming.ii, expr: "65 // pu"}}
constraints: ["pu != 13 or clock == 200000000"]
"""


def read(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    spec = d / "spec.yaml"
    from conftest import fill
    spec.write_text(fill(SPEC))
    r = stereovp("sweep", spec, "-o", d / "out", "-j", 2)
    assert r.returncode == 0, r.stderr
    return spec, d / "out", r


def test_one_row_per_point_in_design_order(swept):
    _, out, r = swept
    rows = read(out / "results.csv")
    # grid 2 x 3 less (pu 13 at 100 MHz)
    assert [(x["p.clock"], x["p.pu"]) for x in rows] == [
        ("100MHz", "65"), ("100MHz", "7"), ("200MHz", "65"), ("200MHz", "13"), ("200MHz", "7")]
    assert "5 points (grid); 1 dropped by the constraints" in r.stderr
    assert "5/5 done, 2 failed, 0 remaining" in r.stderr
    for x in rows:
        assert x["p.hamming_ii"] == str(65 // int(x["p.pu"]))


def test_an_invalid_point_is_a_row_with_the_validators_message(swept):
    _, out, _ = swept
    bad = [x for x in read(out / "results.csv") if x["p.pu"] == "7"]
    assert len(bad) == 2
    for x in bad:
        assert x["status"] == "invalid" and x["exit_status"] == "2" and x["fps_measured"] == ""
        assert "--set components.hamming.parallel_units=7:1:" in x["error"]
        assert "parallel_units 7 does not divide the 65 disparity candidates" in x["error"]


def test_figures_follow_the_timing_analysis(swept):
    _, out, _ = swept
    rows = {(x["p.clock"], x["p.pu"]): x for x in read(out / "results.csv") if x["status"] == "ok"}
    assert len(rows) == 3
    for (clock, pu), x in rows.items():
        f = {"100MHz": 100e6, "200MHz": 200e6}[clock]
        ii = 65 // int(pu)
        assert x["frames"] == str(FRAMES) and x["exit_status"] == "0"
        # The block at the largest II needs W x H x II cycles a frame: neither figure beats that.
        assert float(x["fps_analytic"]) <= f / (W * H * ii) * (1 + 1e-9)
        assert float(x["fps_measured"]) <= f / (W * H * ii) * (1 + 1e-9)
        assert abs(float(x["fps_measured"]) * float(x["frame_s"]) - 1) < 1e-9
        assert float(x["latency_s"]) >= W * H * ii / f
        for col in [c for c in x if c.endswith(".busy")]:
            assert 0.0 <= float(x[col]) <= 1.0, col
    # Hamming LUTs: parallel_units x 16 x census_bits // 5 (catalog); nothing else changes with pu.
    assert int(rows[("200MHz", "65")]["lut"]) - int(rows[("200MHz", "13")]["lut"]) == (65 - 13) * (16 * 48 // 5)
    assert rows[("200MHz", "65")]["bram18k"] == rows[("200MHz", "13")]["bram18k"]
    # pu 13 takes 5 cycles a pixel: slower than pu 65 at the same clock.
    assert float(rows[("200MHz", "13")]["fps_measured"]) < float(rows[("200MHz", "65")]["fps_measured"])
    assert rows[("200MHz", "13")]["critical_stage"] == "hamming"


def test_report_and_row_agree(swept):
    _, out, _ = swept
    for x in read(out / "results.csv"):
        result = json.loads((out / "points" / x["point"] / "result.json").read_text())
        if x["status"] != "ok":
            continue
        report = json.loads((out / "points" / x["point"] / "report.json").read_text())
        assert float(x["fps_measured"]) == report["pipeline"]["measured"]["fps"]
        assert result["row"]["fps_analytic"] == report["pipeline"]["analytic"]["fps"]
        assert float(x["hp0.read.busy"]) == report["bus"]["links"]["hp0.read"]["busy_fraction"]


def test_resume_reruns_nothing_and_writes_the_same_table(swept, tmp_path):
    spec, out, _ = swept
    before = (out / "results.csv").read_bytes(), (out / "results.parquet").read_bytes()
    r = stereovp("sweep", spec, "-o", out)
    assert r.returncode == 0, r.stderr
    assert "5 points already done (resumed)" in r.stderr
    assert "0 new points" in r.stderr
    assert ((out / "results.csv").read_bytes(), (out / "results.parquet").read_bytes()) == before


def test_an_interrupted_sweep_resumes_the_missing_points(swept, tmp_path):
    spec, out, _ = swept
    copy = tmp_path / "out"
    os.makedirs(copy / "points")
    rows = read(out / "results.csv")
    kept = rows[2]["point"]
    os.symlink(out / "points" / kept, copy / "points" / kept)
    r = stereovp("sweep", spec, "-o", copy, "-j", 2)
    assert r.returncode == 0, r.stderr
    assert "1 points already done (resumed)" in r.stderr and "4 new points" in r.stderr
    # Every run again gives what the first sweep got: the table is deterministic.
    assert (copy / "results.csv").read_bytes() == (out / "results.csv").read_bytes()


def test_dask_local_cluster_gives_the_same_table(swept, tmp_path):
    distributed = pytest.importorskip("distributed")
    spec, out, _ = swept
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1",
                                  dashboard_address=None, processes=True) as cluster:
        r = stereovp("sweep", spec, "-o", tmp_path / "dask", "--dask", cluster.scheduler_address)
        assert r.returncode == 0, r.stderr
        with distributed.Client(cluster.scheduler_address) as client:
            worker_pids = set(client.run(os.getpid).values())
    ran_in = {json.loads(p.read_text())["ran_in_pid"] for p in (tmp_path / "dask" / "points").glob("*/result.json")
              if "ran_in_pid" in json.loads(p.read_text())}
    assert ran_in and ran_in <= worker_pids      # the runs happened on the cluster's workers
    assert (tmp_path / "dask" / "results.csv").read_bytes() == (out / "results.csv").read_bytes()
    assert (tmp_path / "dask" / "results.parquet").read_bytes() == (out / "results.parquet").read_bytes()


def test_unreachable_scheduler_is_a_setup_error(swept, tmp_path):
    spec, _, _ = swept
    r = stereovp("sweep", spec, "-o", tmp_path / "x", "--dask", "tcp://127.0.0.1:9")
    assert r.returncode == 1
    assert "--dask tcp://127.0.0.1:9: cannot reach the scheduler" in r.stderr


def test_bad_spec_through_the_binary(spec_file, tmp_path):
    spec = spec_file("base: {base}\nfirmware: {firmware}\nparameters: {ii: {set: components.median.ii, values: [1]}}\n"
                     "samples: 0\n")
    r = stereovp("sweep", spec, "-o", tmp_path / "out")
    assert r.returncode == 2
    assert f"{spec}:4:10: error: samples: must be at least 1, got 0" in r.stderr
    (tmp_path / "a_file").write_text("")
    good = spec_file("base: {base}\nfirmware: {firmware}\nparameters: {ii: {set: components.median.ii, values: [1]}}\n",
                     name="good.yaml")
    r = stereovp("sweep", good, "-o", tmp_path / "a_file")
    assert r.returncode == 2
    assert f"stereovp sweep: {tmp_path / 'a_file' / 'points'}: Not a directory" in r.stderr
    r = stereovp("sweep", "--help")
    assert r.returncode == 0 and "--dask SCHEDULER" in r.stdout


def test_timing_only_sweep_gives_the_same_table(swept, tmp_path):
    """timing_only: true passes --timing-only to every run; timing does not depend on pixels."""
    spec, out, _ = swept
    fast = tmp_path / "timing_only.yaml"
    fast.write_text(spec.read_text() + "timing_only: true\n")
    r = stereovp("sweep", fast, "-o", tmp_path / "out", "-j", 2)
    assert r.returncode == 0, r.stderr
    assert read(tmp_path / "out" / "results.csv") == read(out / "results.csv")
    for x in read(tmp_path / "out" / "results.csv"):
        if x["status"] == "ok":
            report = json.loads((tmp_path / "out" / "points" / x["point"] / "report.json").read_text())
            assert report["timing_only"] is True
