"""The catalog hash: SHA-256 over everything a resolved config depends on.

That is the block catalog (gen/blocks/*.yaml), the schemas (gen/schema/*.yaml)
and the validator's own Python (gen/*.py, gen/config/*.py): each file's path
relative to gen/, a NUL, its bytes, a NUL, in sorted path order. The
generator compiles it into the VP (stereovp/catalog_hash.h) and the validator
writes it into every resolved config (`_catalog_hash`), so the VP refuses a
config validated by rules other than those its register tables and models
were built from, and its config cache never serves a result of other rules.
"""
from __future__ import annotations

import glob
import hashlib
import os

GEN_DIR = os.path.dirname(os.path.abspath(__file__))
PATTERNS = ("blocks/*.yaml", "schema/*.yaml", "*.py", "config/*.py")


def hashed_files(root: str = GEN_DIR):
    """Paths relative to root, sorted."""
    found = set()
    for pattern in PATTERNS:
        found.update(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, pattern)))
    return sorted(found)


def catalog_hash(root: str = GEN_DIR) -> str:
    digest = hashlib.sha256()
    for rel in hashed_files(root):
        digest.update(rel.replace(os.sep, "/").encode() + b"\0")
        with open(os.path.join(root, rel), "rb") as fh:
            digest.update(fh.read())
        digest.update(b"\0")
    return digest.hexdigest()
