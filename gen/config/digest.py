"""The SoC config's identity: SHA-256 of the resolved config without source locations.

soc.h carries it as SOC_CONFIG_SHA256 (and the firmware's .note.stereovp.config
note); `python3 -m gen.config` prints it as `_config_sha256`, so the VP can warn
when it runs firmware built for another config. Locations are left out so the
same config gives the same hash wherever the file lives; so is the catalog hash
the validator adds (the VP checks that one itself).
"""
from __future__ import annotations

import hashlib
import json
from typing import Any


# Source locations and the keys the validator adds to its output.
_NOT_CONFIG = {"_loc", "_config_sha256", "_catalog_hash"}


def _strip_locations(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _strip_locations(v) for k, v in value.items() if k not in _NOT_CONFIG}
    if isinstance(value, list):
        return [_strip_locations(v) for v in value]
    return value


def config_sha256(resolved: Any) -> str:
    text = json.dumps(_strip_locations(resolved), sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
