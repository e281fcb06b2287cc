"""Shared helpers for the generator tests (run from the repository root)."""
import glob
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)


def run(*args, cwd=ROOT):
    """Run a module of this repo with Debian's python (jinja2/yaml live there)."""
    return subprocess.run([sys.executable, *args], cwd=cwd, capture_output=True, text=True)


def repo_config(path, catalog):
    """A config of the repository (path relative to its root), resolved by the validator."""
    from gen.config import load_config
    return load_config(os.path.join(ROOT, path), catalog=catalog)


@pytest.fixture(scope="session")
def catalog():
    from gen import catalog as cat
    return cat.load()


CONFIGS = sorted(glob.glob(os.path.join(ROOT, "configs", "*.yaml"))) + [
    os.path.join(ROOT, "tests", "configs", f"{name}.yaml") for name in ("pipeline_small", "two_clocks")]
CONFIG_NAMES = [os.path.splitext(os.path.basename(c))[0] for c in CONFIGS] + ["all_blocks"]

# Narrower than the catalog defaults where the default would only make the
# simulations and syntheses slower; any other hls type runs at its defaults.
SMALL_PARAMS = {"hamming_correlation": {"max_disparity": 15, "census_bits": 24},
                "lr_check": {"max_disparity": 15}, "census_transform": {"window": 5},
                "stereo_bm": {"window": 5, "ndisp": 16}, "sgbm": {"ndisp": 16, "parallel_units": 16},
                "remap": {"win_rows": 8}, "rectify_map": {"latency": 8},
                "adsw_matching": {"window": 5, "max_disparity": 15, "parallel_disparities": 16, "parallel_rows": 5},
                "adsw_refine": {"vote_window": 7, "max_disparity": 15},
                "crossb_preprocess": {"tophat_radius": 1},
                "crossb_matching": {"max_arm": 3, "max_disparity": 15, "parallel_disparities": 16},
                "crossb_refine": {"max_arm": 3, "max_disparity": 15, "parallel_disparities": 16}}


def all_blocks_config(catalog):
    """A config with one instance of every hls type of the catalog, 64x32 frames:
    a new block type is linted, simulated and synthesised without a test edit."""
    lines = ["platform: {name: all_blocks, description: every hls block type once}",
             "cpu: {frequency: 1.2GHz}",
             "interconnect: {ports: {hp0: {data_width: 128, clock: 250MHz}}}",
             "components:", "  ddr: {type: ddr4, base: 0x0, size: 2GiB}"]
    hls = [b for b in catalog if b.kind == "hls"]
    for i, block in enumerate(hls):
        params = {"type": block.type, "base": hex(0xA0000000 + i * 0x10000), "max_width": 64, "max_height": 32}
        params.update(SMALL_PARAMS.get(block.type, {}))
        lines.append(f"  {block.type}_0: {{" + ", ".join(f"{k}: {v}" for k, v in params.items()) + "}")
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="session")
def generated(tmp_path_factory, catalog):
    """Every config generated once: name -> output directory."""
    base = tmp_path_factory.mktemp("rtl")
    out = {}
    synthetic = base / "all_blocks.yaml"
    synthetic.write_text(all_blocks_config(catalog))
    for cfg in CONFIGS + [str(synthetic)]:
        name = os.path.splitext(os.path.basename(cfg))[0]
        r = run("-m", "gen", os.path.relpath(cfg, ROOT) if cfg.startswith(ROOT) else cfg, "-o", str(base / name))
        assert r.returncode == 0, r.stderr
        out[name] = base / name
    return out


def pypi_dir(var, folder):
    """The folder run.sh installs PyPI packages into (`var` overrides build/<folder>),
    absolute: the tools run from other directories (an output, a FuseSoC work root)."""
    return os.path.abspath(os.environ.get(var, os.path.join(ROOT, "build", folder)))


def pypi_env(var, folder, module):
    """An environment whose python imports `module`: from pypi_dir(var, folder), or
    this interpreter's own."""
    env = dict(os.environ)
    deps = pypi_dir(var, folder)
    if os.path.isdir(os.path.join(deps, module)):
        env["PYTHONPATH"] = deps
        return env
    probe = subprocess.run([sys.executable, "-c", f"import {module}"], capture_output=True)
    return env if probe.returncode == 0 else None
