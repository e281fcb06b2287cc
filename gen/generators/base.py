"""Generator base class, Jinja2 environment and all-or-nothing output directories."""
from __future__ import annotations

import os
import shutil
import tempfile
from typing import Any, Dict, List, Optional

import jinja2

from ..catalog import Catalog

TEMPLATES_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "templates")


def _hex(value: int, digits: int = 0) -> str:
    return f"0x{value:0{digits}X}"


def _c_int(value: int, hexa: bool = False) -> str:
    """C99 integer literal for an unsigned quantity (ull past 32 bits)."""
    text = f"0x{value:X}" if hexa else str(value)
    return text + ("u" if value < (1 << 32) else "ull")


def make_env() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES_DIR),
                             undefined=jinja2.StrictUndefined, trim_blocks=True,
                             lstrip_blocks=True, keep_trailing_newline=True, autoescape=False)
    env.filters["hex"] = _hex
    env.filters["c_int"] = _c_int
    env.filters["add_suffix"] = lambda text, suffix: f"{text}{suffix}"
    env.filters["prefix"] = lambda text, prefix: f"{prefix}{text}"
    return env


class OutputDir:
    """Collects files in a staging directory; commit() moves it into place at once.

    On any error the staging directory is removed and the destination is left
    as it was, so a failed run never leaves partial output.
    """

    def __init__(self, dest: str):
        self.dest = os.path.abspath(dest)
        parent = os.path.dirname(self.dest)
        os.makedirs(parent, exist_ok=True)
        self.stage = tempfile.mkdtemp(prefix=".gen-", dir=parent)
        self.files: List[str] = []

    def write(self, rel: str, text: str) -> None:
        path = os.path.join(self.stage, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
        self.files.append(rel)

    def commit(self) -> None:
        old = None
        if os.path.exists(self.dest):
            old = self.dest + f".old-{os.getpid()}"
            os.rename(self.dest, old)
        os.rename(self.stage, self.dest)
        if old:
            shutil.rmtree(old, ignore_errors=True)

    def discard(self) -> None:
        shutil.rmtree(self.stage, ignore_errors=True)

    def __enter__(self) -> "OutputDir":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.commit()
        else:
            self.discard()


class Generator:
    """One kind of output. validate() may reject a config; generate() writes files.

    Instances hold only the catalog and the template environment, so one
    generator object can serve any number of configs.
    """

    template: str = ""

    def __init__(self, catalog: Catalog, env: jinja2.Environment):
        self.catalog, self.env = catalog, env

    def validate(self, config: Optional[Dict[str, Any]]) -> None:
        """Raise GenError for what this output cannot represent (default: nothing)."""

    def generate(self, config: Optional[Dict[str, Any]], out: OutputDir) -> None:
        raise NotImplementedError

    def render(self, template: str, **context: Any) -> str:
        return self.env.get_template(template).render(**context)
