"""Config loading and validation: the one implementation the VP and gen share.

    resolved = load_config("configs/zu9eg.yaml", ["cpu.frequency=800MHz"])

raises GenError (every diagnostic, file:line:col) on bad input.
"""
from __future__ import annotations

from typing import Any, Dict, Iterable, Optional

from .. import catalog as catalog_mod
from ..errors import Errors, GenError
from ..yamlnode import load_file
from . import overrides
from .checks import CrossChecker
from .schema import Resolver, load_schema

__all__ = ["load_config", "GenError"]


def load_config(path: str, sets: Iterable[str] = (),
                catalog: Optional[catalog_mod.Catalog] = None) -> Dict[str, Any]:
    cat = catalog or catalog_mod.load()
    schema = load_schema()
    root = load_file(path)
    errors = Errors()
    if root.kind != "map":
        errors.add(root.loc, "", "a config file is a map (platform, cpu, interconnect, components, streams, buffers)")
        errors.raise_if_any()
    overrides.apply(root, list(sets), schema, errors)
    errors.raise_if_any()
    resolver = Resolver(schema, cat, errors)
    resolved = resolver.resolve(root)
    if not errors:   # cross checks need every value resolved
        CrossChecker(resolved, resolver.locs, cat, errors).run()
    errors.raise_if_any()
    return resolved
