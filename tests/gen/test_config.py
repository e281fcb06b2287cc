"""gen.config: resolved JSON of the default config, every bad-config kind, --set."""
import glob
import json
import os
import re

import pytest

from conftest import ROOT, run

BAD = sorted(glob.glob(os.path.join(ROOT, "tests", "configs", "bad", "*.yaml")))


def resolve(*sets, config="configs/zu9eg.yaml"):
    args = ["-m", "gen.config", config]
    for s in sets:
        args += ["--set", s]
    return run(*args)


def comp(cfg, name):
    return next(c for c in cfg["components"] if c["name"] == name)


def test_default_config_resolves_units():
    r = resolve()
    assert r.returncode == 0, r.stderr
    cfg = json.loads(r.stdout)
    assert cfg["cpu"]["frequency"] == 1200000000
    assert cfg["cpu"]["quantum"] == 1000000           # 1us in ps
    assert cfg["cpu"]["cpi"] == 1.0
    ddr = comp(cfg, "ddr")
    assert ddr["size"] == 2147483648
    assert ddr["transfer_rate"] == 2400000000
    assert ddr["latency"] == 60000
    assert comp(cfg, "ocm")["size"] == 262144
    assert comp(cfg, "ocm")["latency"] == 10000     # catalog default 10ns
    assert cfg["interconnect"]["mmio_latency"] == 40000
    assert cfg["interconnect"]["ports"]["hp0"]["clock"] == 250000000
    assert comp(cfg, "dma0")["base"] == 0xA0000000
    assert comp(cfg, "dma0")["irqs"] == {"mm2s": 121, "s2mm": 122, "_loc": "configs/zu9eg.yaml:52:5"}
    assert [c["name"] for c in cfg["components"]] == ["ddr", "ocm", "uart0", "gic", "dma0", "apu", "scntrs"]


def test_default_config_locations_and_regions():
    cfg = json.loads(resolve().stdout)
    assert cfg["_loc"] == "configs/zu9eg.yaml:4:1"
    assert cfg["cpu"]["_loc"] == "configs/zu9eg.yaml:9:3"
    gic = comp(cfg, "gic")
    assert [(r["name"], r["base"], r["size"]) for r in gic["regions"]] == [
        ("distributor", 0xF9010000, 4096), ("cpu_interface", 0xF9020000, 8192)]
    stream = cfg["streams"][0]
    assert stream["width"] == 64 and stream["depth"] == 16
    assert (stream["from_instance"], stream["from_port"]) == ("dma0", "m_axis_mm2s")


@pytest.mark.parametrize("path", BAD, ids=[os.path.basename(p) for p in BAD])
def test_bad_config(path):
    """Each file lists its exact expected diagnostics in '# expect:' comment lines."""
    rel = os.path.relpath(path, ROOT)
    # Some files test encodings (Latin-1 bytes, UTF-16): their ASCII '# expect:' lines
    # are read with NULs dropped and undecodable bytes replaced.
    text = open(path, "rb").read().replace(b"\0", b"").decode("utf-8", errors="replace")
    expected = [f"{rel}:{line[len('# expect: '):]}" for line in text.splitlines()
                if line.startswith("# expect: ")]
    assert expected, "a bad config must say what it expects"
    r = run("-m", "gen.config", rel)
    assert r.returncode == 2
    assert r.stdout == ""
    assert r.stderr.splitlines() == expected


SET_CASES = [
    ("cpu.frequncy=1GHz", "--set cpu.frequncy=1GHz:1:1: error: cpu.frequncy: unknown key 'frequncy' (did you mean 'frequency'?)"),
    ("cpu.frequency=fast", "--set cpu.frequency=fast:1:15: error: cpu.frequency: expected a frequency such as '150MHz' or an integer in Hz, got 'fast'"),
    ("components.dma0.max_burst=300", "--set components.dma0.max_burst=300:1:27: error: components.dma0.max_burst: '300' is out of range 2..256"),
    ("components.dma9.clock=1MHz", "--set components.dma9.clock=1MHz:1:1: error: components.dma9: no entry 'dma9' (did you mean 'dma0'?)"),
    ("components.dma0.port=hp7", "--set components.dma0.port=hp7:1:22: error: components.dma0.port: unknown interconnect port 'hp7' (did you mean 'hp3'?)"),
    ("components.ddr.type=ddr5", "--set components.ddr.type=ddr5:1:21: error: components.ddr.type: unknown component type 'ddr5' (did you mean 'ddr4'?)"),
    ("components.dma0.data_width=48", "--set components.dma0.data_width=48:1:28: error: components.dma0.data_width: '48' must be a power of two"),
    ("streams[0].to=dma0.m_axis_mm2s", "--set streams[0].to=dma0.m_axis_mm2s:1:15: error: streams[0].to: direction mismatch: dma0.m_axis_mm2s is an 'out' port, a stream destination must be an 'in' port"),
    ("streams.3.depth=4", "--set streams.3.depth=4:1:1: error: streams.3: no element 3 in a list of 1"),
    ("cpu.frequency.x=1", "--set cpu.frequency.x=1:1:1: error: cpu.frequency.x: cannot set a key below a scalar value"),
    ("cpu", "--set cpu:1:1: error: cpu: expected KEY.PATH=VALUE"),
    ("components.dma0.irq_mm2s=53", "--set components.dma0.irq_mm2s=53:1:26: error: components.dma0.irq_mm2s: interrupt 53 is already used by uart0.irq"),
]


@pytest.mark.parametrize("arg,message", SET_CASES, ids=[c[0] for c in SET_CASES])
def test_bad_set(arg, message):
    r = resolve(arg)
    assert r.returncode == 2
    assert r.stderr.splitlines() == [message]


def test_set_overrides_values_like_the_file():
    r = resolve("cpu.frequency=800MHz", "components.ddr.size=0x40000000",
                "streams[0].depth=64", "components.dma0.stream_width=32")
    assert r.returncode == 0, r.stderr
    cfg = json.loads(r.stdout)
    assert cfg["cpu"]["frequency"] == 800000000
    assert comp(cfg, "ddr")["size"] == 1 << 30
    assert cfg["streams"][0]["depth"] == 64 and cfg["streams"][0]["width"] == 32
    assert cfg["cpu"]["_loc"] == "configs/zu9eg.yaml:9:3"


def test_validating_a_parsed_tree_leaves_it_as_it_was():
    """A sweep parses its base once and validates each point from that tree."""
    from gen.config import load_config, validate_tree
    from gen.yamlnode import load_file
    path = os.path.join(ROOT, "configs", "zu9eg.yaml")
    tree = load_file(path)
    before = tree.plain()
    sets = ["cpu.frequency=800MHz", "streams[0].depth=64", "components.ocm.latency=5ns"]
    first = validate_tree(tree, sets)
    assert tree.plain() == before
    assert first == load_config(path, sets)
    assert validate_tree(tree) == load_config(path)
    assert first["cpu"]["frequency"] == 800000000 and validate_tree(tree)["cpu"]["frequency"] != 800000000


def test_set_adds_a_key_the_file_omits():
    cfg = json.loads(resolve("components.ocm.latency=5ns").stdout)
    assert comp(cfg, "ocm")["latency"] == 5000


def test_unreadable_file():
    r = run("-m", "gen.config", "configs/does_not_exist.yaml")
    assert r.returncode == 2
    assert r.stderr.startswith("configs/does_not_exist.yaml:1:1: error: cannot read file")


def test_units():
    from gen.units import parse_quantity
    assert parse_quantity("size", "256KiB") == 262144
    assert parse_quantity("frequency", "150MHz") == 150000000
    assert parse_quantity("time", "1.5ns") == 1500
    assert parse_quantity("size", "0x1000") == 4096
    with pytest.raises(ValueError, match="not a whole number of ps"):
        parse_quantity("time", "0.1ps")
    with pytest.raises(ValueError):
        parse_quantity("size", True)


@pytest.mark.parametrize("path", BAD, ids=[os.path.basename(p) for p in BAD])
def test_generator_rejects_bad_config_without_output(path, tmp_path):
    """python3 -m gen shares the validation: same messages, exit 2, nothing written."""
    rel = os.path.relpath(path, ROOT)
    r = run("-m", "gen", rel, "-o", str(tmp_path / "out"))
    assert r.returncode == 2
    assert r.stderr == run("-m", "gen.config", rel).stderr
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("encoding", ["utf-16", "utf-16-be", "utf-32", "utf-8-sig"])
def test_utf16_and_utf32_with_a_byte_order_mark_read_like_utf8(encoding, tmp_path):
    # YAML 1.2 (5.2) lets a stream be UTF-16 or UTF-32 when it starts with a byte order mark.
    text = open(os.path.join(ROOT, "configs", "zu9eg.yaml"), encoding="utf-8").read()
    path = tmp_path / "zu9eg.yaml"
    data = text.encode(encoding)
    if encoding == "utf-16-be":
        data = "\ufeff".encode(encoding) + data
    path.write_bytes(data)
    r = run("-m", "gen.config", str(path))
    assert r.returncode == 0, r.stderr
    reference = json.loads(resolve().stdout)
    mine = json.loads(r.stdout)
    strip = lambda cfg: json.loads(json.dumps(cfg).replace(str(path), "configs/zu9eg.yaml"))
    assert strip(mine) == reference


def test_text_that_looks_like_a_date_stays_text(tmp_path):
    path = tmp_path / "dated.yaml"
    text = open(os.path.join(ROOT, "configs", "zu9eg.yaml"), encoding="utf-8").read()
    path.write_text(re.sub(r"(?m)^  description: .*$", "  description: 2024-05-01", text, count=1))
    r = run("-m", "gen.config", str(path))
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["platform"]["description"] == "2024-05-01"


@pytest.mark.parametrize("path, message", [
    ("configs", "configs:1:1: error: cannot read file: is a directory"),
    ("/dev/zero", "/dev/zero:1:1: error: cannot read file: not a regular file"),
])
def test_directories_and_devices_are_not_read(path, message):
    r = run("-m", "gen.config", path)
    assert r.returncode == 2
    assert r.stderr.splitlines() == [message]


@pytest.mark.parametrize("arg, message", [
    ("cpu.cpi=.nan", "--set cpu.cpi=.nan:1:9: error: cpu.cpi: expected a finite number, got 'nan'"),
    ("cpu.cpi=.inf", "--set cpu.cpi=.inf:1:9: error: cpu.cpi: expected a finite number, got 'inf'"),
    ("components.ddr.base=-1", "--set components.ddr.base=-1:1:21: error: components.ddr.base: '-1' is out of "
     "range 0..0xFFFFFFFFFFFFFFFF (an unsigned 64-bit value)"),
])
def test_bad_numbers_by_override(arg, message):
    r = resolve(arg)
    assert r.returncode == 2
    assert r.stderr.splitlines() == [message]


CHAINED = """type: chained
kind: hls
c_prefix: CHAINED
description: expression defaults that read expression defaults declared after them
params:
  units: {type: int, default: "lanes * 2", min: 1, max: 256}
  lanes: {type: int, default: "ndisp // 4", min: 1, max: 256}
  ndisp: {type: int, default: 64, min: 1, max: 256}
latency: "units + 3"
"""


@pytest.mark.parametrize("given,expected", [
    ("", (64, 16, 32, 35)), (", ndisp: 128", (128, 32, 64, 67)), (", lanes: 5", (64, 5, 10, 13))])
def test_expression_defaults_resolve_whatever_their_order(tmp_path, given, expected):
    """A default reads the resolved value of another, in whichever order the entry lists them."""
    from gen import catalog as cat
    from gen.config import load_config
    blocks = tmp_path / "blocks"
    blocks.mkdir()
    for f in glob.glob(os.path.join(ROOT, "gen", "blocks", "*.yaml")):
        (blocks / os.path.basename(f)).write_text(open(f).read())
    (blocks / "chained.yaml").write_text(CHAINED)
    text = open(os.path.join(ROOT, "configs", "zu9eg.yaml")).read().replace(
        "components:\n", f"components:\n  ch: {{type: chained, base: 0xA0F00000{given}}}\n", 1)
    (tmp_path / "soc.yaml").write_text(text)
    ch = comp(load_config(str(tmp_path / "soc.yaml"), catalog=cat.load(str(blocks))), "ch")
    assert (ch["ndisp"], ch["lanes"], ch["units"], ch["latency"]) == expected
