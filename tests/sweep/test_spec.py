"""Sweep specs: the bad-spec corpus (exact messages, exit 2), wildcard keys,
the designs (grid, random, Latin hypercube), derived values and constraints."""
import glob
import itertools
import os
import re
import subprocess
import sys

import pytest
import yaml

from conftest import CENSUS, ROOT, fill

from gen.sweep import design, keys
from gen.sweep.spec import load_spec

BAD = sorted(glob.glob(os.path.join(os.path.dirname(__file__), "bad", "*.yaml")))


def sweep_module(*args):
    return subprocess.run([sys.executable, "-m", "gen.sweep", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, env={**os.environ, "STEREOVP_BIN": "/bin/true"})


@pytest.mark.parametrize("path", BAD, ids=lambda p: os.path.basename(p)[:-5])
def test_bad_spec_is_refused_with_its_location(path, tmp_path):
    text = open(path).read()
    expected = re.findall(r"^# expect: (.*)$", text, re.M)
    assert expected, f"{path} has no # expect: line"
    spec = tmp_path / os.path.basename(path)
    spec.write_text(fill(text))
    r = sweep_module("sweep", spec, "-o", tmp_path / "out")
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    for e in expected:
        assert any(line.startswith(f"{spec}:{e}") for line in lines), (e, r.stderr)
    assert not (tmp_path / "out").exists()


def test_bad_point_value_in_base_config_is_fatal(spec_file, tmp_path):
    """The base config itself must validate (a point's bad value is a row, not this)."""
    bad = tmp_path / "bad_base.yaml"
    bad.write_text(CENSUS.read_text().replace("ii: 1, max_width: 640,\n              max_height: 480, window: 3, irq: 125",
                                              "ii: 0, max_width: 640,\n              max_height: 480, window: 3, irq: 125"))
    spec = spec_file(f"base: {bad}\nfirmware: {{firmware}}\nparameters: {{ii: {{set: components.median.ii, values: [1]}}}}\n")
    r = sweep_module("sweep", spec, "-o", tmp_path / "out")
    assert r.returncode == 2
    assert re.search(rf"^{re.escape(str(bad))}:\d+:\d+: error: components.mean_left.ii: ", r.stderr, re.M), r.stderr


def _types_with(param):
    """Catalog types declaring `param`, read from the catalog files themselves."""
    out = set()
    for f in glob.glob(os.path.join(ROOT, "gen", "blocks", "*.yaml")):
        block = yaml.safe_load(open(f))
        if param in (block.get("params") or {}) or (block.get("kind") == "hls" and param in ("clock", "ii")):
            out.add(block["type"])
    return out


def test_wildcards_expand_against_the_base_config():
    from gen.config import load_config
    tree = keys.config_tree(load_config(str(CENSUS)))
    components = yaml.safe_load(CENSUS.read_text())["components"]
    with_clock = [n for n, c in components.items() if c["type"] in _types_with("clock")]
    assert keys.expand("components.*.clock", tree) == [f"components.{n}.clock" for n in with_clock]
    assert "components.dma_left.clock" in keys.expand("components.*.clock", tree)
    assert keys.expand("components.{mean_left,mean_right}.ii", tree) == [
        "components.mean_left.ii", "components.mean_right.ii"]
    assert keys.expand("streams.*.depth", tree) == [f"streams.{i}.depth" for i in range(10)]
    assert keys.expand("interconnect.ports.hp?.data_width", tree) == [
        "interconnect.ports.hp0.data_width", "interconnect.ports.hp1.data_width"]
    with pytest.raises(KeyError):
        keys.expand("components.*", tree)     # maps are not values
    assert keys.expand_braces("a.{b,c}.{d,e}") == ["a.b.d", "a.b.e", "a.c.d", "a.c.e"]


GRID = """
base: {base}
firmware: {firmware}
parameters:
  clock: {set: "components.*.clock", values: [100MHz, 150MHz, 200MHz]}
  ii: {set: "components.{mean_left,mean_right}.ii", range: {from: 1, to: 4, step: 1}}
  depth: {set: "streams.*.depth", values: [4, 16]}
derived:
  slow: {set: components.median.ii, expr: "ii * 2 if clock > 100000000 else ii"}
constraints: ["ii <= 2 or clock == 100000000", "depth * ii != 64"]
"""


def test_grid_is_the_product_less_the_constrained(spec_file):
    spec = load_spec(str(spec_file(GRID)))
    d = design.build(spec)
    hz = {"100MHz": 100e6, "150MHz": 150e6, "200MHz": 200e6}
    want = [(c, i, dp) for c, i, dp in itertools.product(hz, [1, 2, 3, 4], [4, 16])
            if (i <= 2 or hz[c] == 100e6) and dp * i != 64]
    assert [(p.params["clock"], p.params["ii"], p.params["depth"]) for p in d.points] == want
    assert d.dropped == 24 - len(want)
    for p in d.points:
        slow = p.params["ii"] * 2 if hz[p.params["clock"]] > 100e6 else p.params["ii"]
        assert p.params["slow"] == slow
        assert f"components.median.ii={slow}" in p.sets
        assert f"components.hamming.clock={p.params['clock']}" in p.sets
        assert f"streams.9.depth={p.params['depth']}" in p.sets
    assert len({p.id for p in d.points}) == len(d.points)


LHS = """
base: {base}
firmware: {firmware}
design: lhs
samples: 12
seed: 7
parameters:
  eff: {set: components.ddr.efficiency, uniform: [0.4, 0.9]}
  clock: {set: components.hamming.clock, uniform: [100MHz, 220MHz]}
  ii: {set: components.median.ii, values: [1, 2, 3, 4]}
"""


def test_latin_hypercube_uses_every_stratum_once(spec_file):
    spec = load_spec(str(spec_file(LHS)))
    points = design.build(spec).points
    assert len(points) == 12
    for name, low, high in (("eff", 0.4, 0.9), ("clock", 100e6, 220e6)):
        strata = sorted(int((p.params[name] - low) / (high - low) * 12) for p in points)
        assert strata == list(range(12)), name
    assert all(isinstance(p.params["clock"], int) for p in points)   # units give integers (Hz)
    counts = {v: sum(p.params["ii"] == v for p in points) for v in (1, 2, 3, 4)}
    assert counts == {1: 3, 2: 3, 3: 3, 4: 3}    # 12 strata over 4 values: 3 each


def test_random_design_is_seeded(spec_file):
    text = LHS.replace("design: lhs", "design: random")
    a = [p.params for p in design.build(load_spec(str(spec_file(text)))).points]
    b = [p.params for p in design.build(load_spec(str(spec_file(text)))).points]
    c = [p.params for p in design.build(load_spec(str(spec_file(text.replace("seed: 7", "seed: 8"))))).points]
    assert a == b and a != c
    assert all(0.4 <= p["eff"] <= 0.9 and 100e6 <= p["clock"] <= 220e6 for p in a)
