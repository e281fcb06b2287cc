"""The config hash: one value in soc.h and in gen.config's output, independent of where the file lives."""
import hashlib
import json
import re
import shutil

from pathlib import Path

from conftest import ROOT, run

ROOT = Path(ROOT)


def resolved(path, *sets):
    args = ["-m", "gen.config", str(path)]
    for s in sets:
        args += ["--set", s]
    r = run(*args)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def without_locations(v):
    if isinstance(v, dict):
        return {k: without_locations(x) for k, x in v.items() if k not in ("_loc", "_config_sha256", "_catalog_hash")}
    if isinstance(v, list):
        return [without_locations(x) for x in v]
    return v


def test_hash_is_sha256_of_the_resolved_config_without_locations():
    cfg = resolved(ROOT / "configs/zu9eg.yaml")
    text = json.dumps(without_locations(cfg), sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    assert cfg["_config_sha256"] == hashlib.sha256(text.encode()).hexdigest()


def test_hash_ignores_the_files_location_and_follows_overrides(tmp_path):
    copy = tmp_path / "elsewhere.yaml"
    shutil.copy(ROOT / "configs/zu9eg.yaml", copy)
    here = resolved(ROOT / "configs/zu9eg.yaml")["_config_sha256"]
    assert resolved(copy)["_config_sha256"] == here
    assert resolved(copy, "cpu.frequency=800MHz")["_config_sha256"] != here


def test_soc_h_carries_the_same_hash(tmp_path):
    r = run("-m", "gen", "configs/zu9eg.yaml", "-o", str(tmp_path / "out"))
    assert r.returncode == 0, r.stderr
    soc_h = (tmp_path / "out/include/soc.h").read_text()
    m = re.search(r'#define SOC_CONFIG_SHA256 "([0-9a-f]{64})"', soc_h)
    assert m and m.group(1) == resolved(ROOT / "configs/zu9eg.yaml")["_config_sha256"]
