"""Resolved configs: cached by content under $XDG_CACHE_HOME/stereovp, and
accepted as CONFIG. The cache key is recomputed here independently of the VP."""
import hashlib
import json
import os
import subprocess
import sys

from conftest import ROOT

DEFAULT = "configs/zu9eg.yaml"


def resolved(*sets):
    args = [sys.executable, "-m", "gen.config", DEFAULT]
    for s in sets:
        args += ["--set", s]
    return json.loads(subprocess.run(args, cwd=ROOT, capture_output=True, text=True, check=True).stdout)


def cache_key(path, overrides, catalog_hash):
    """docs/CONTRACTS.md: SHA-256 over length-prefixed fields."""
    h = hashlib.sha256()
    data = (ROOT / path).read_bytes()
    for field in [b"stereovp resolved config v1", catalog_hash.encode(), path.encode(), data,
                  *[o.encode() for o in overrides]]:
        h.update(str(len(field)).encode() + b":" + field)
    return h.hexdigest()


def test_a_run_fills_the_cache_and_the_next_uses_it(stereovp, tmp_path):
    cache = tmp_path / "cache"
    first = stereovp("run", DEFAULT, "--set", "cpu.cpi=1.5", firmware="hello", env={"XDG_CACHE_HOME": str(cache)})
    assert first.rc == 0, first.err
    config = resolved("cpu.cpi=1.5")
    key = cache_key(DEFAULT, ["cpu.cpi=1.5"], config["_catalog_hash"])
    entry = cache / "stereovp" / f"{key}.json"
    assert json.loads(entry.read_text()) == config
    assert sorted(os.listdir(cache / "stereovp")) == [entry.name], "written atomically: no temporary files left"
    # Plant a different, valid result under the same key: the next run must take it from there.
    config["platform"]["name"] = "from-the-cache"
    entry.write_text(json.dumps(config))
    second = stereovp("run", DEFAULT, "--set", "cpu.cpi=1.5", firmware="hello", env={"XDG_CACHE_HOME": str(cache)})
    assert second.rc == 0
    assert second.report["config"] == "from-the-cache"


def test_an_entry_of_another_catalog_is_ignored(stereovp, tmp_path):
    cache = tmp_path / "cache"
    config = resolved()
    key = cache_key(DEFAULT, [], config["_catalog_hash"])
    (cache / "stereovp").mkdir(parents=True)
    stale = dict(config, _catalog_hash="f" * 64, platform=dict(config["platform"], name="stale"))
    (cache / "stereovp" / f"{key}.json").write_text(json.dumps(stale))
    r = stereovp("run", DEFAULT, firmware="hello", env={"XDG_CACHE_HOME": str(cache)})
    assert r.rc == 0
    assert r.report["config"] == "zu9eg", "validated again"
    assert json.loads((cache / "stereovp" / f"{key}.json").read_text()) == config, "and replaced"


def test_an_unwritable_cache_is_skipped_silently(stereovp, tmp_path):
    blocker = tmp_path / "not-a-directory"
    blocker.write_text("")
    r = stereovp("run", DEFAULT, firmware="hello", env={"XDG_CACHE_HOME": str(blocker)})
    assert r.rc == 0 and r.err == ""


def test_a_resolved_config_runs_as_it_is(stereovp, tmp_path):
    config = resolved("cpu.frequency=600MHz")
    path = tmp_path / "resolved.json"
    path.write_text(json.dumps(config))
    r = stereovp("run", path, firmware="hello")
    assert r.rc == 0, r.err
    assert r.report["cpu"]["frequency_hz"] == 600_000_000
