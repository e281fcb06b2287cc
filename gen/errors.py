"""Error reporting with source locations (file:line:col and key path)."""
from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Iterable, List, Optional


@dataclass(frozen=True)
class Loc:
    """A position in a source; line and col are 1-based as editors show them."""

    file: str
    line: int
    col: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"


@dataclass(frozen=True)
class Diagnostic:
    loc: Loc
    path: str
    message: str

    def __str__(self) -> str:
        path = f"{self.path}: " if self.path else ""
        return f"{self.loc}: error: {path}{self.message}"


class GenError(Exception):
    """One or more diagnostics; the CLI prints them all and exits 2."""

    def __init__(self, diagnostics: Iterable[Diagnostic]):
        self.diagnostics: List[Diagnostic] = list(diagnostics)
        super().__init__("\n".join(str(d) for d in self.diagnostics))


class Errors:
    """Collects diagnostics so that one run reports every problem it can find."""

    def __init__(self) -> None:
        self.items: List[Diagnostic] = []

    def add(self, loc: Loc, path: str, message: str) -> None:
        self.items.append(Diagnostic(loc, path, message))

    def __bool__(self) -> bool:
        return bool(self.items)

    def raise_if_any(self) -> None:
        if self.items:
            raise GenError(self.items)


def did_you_mean(word: str, candidates: Iterable[str]) -> str:
    """Suffix like " (did you mean 'x'?)" or "" when nothing is close."""
    close = difflib.get_close_matches(word, sorted(candidates), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def join_path(base: str, key: object) -> str:
    if isinstance(key, int):
        return f"{base}[{key}]"
    return f"{base}.{key}" if base else str(key)


def first_loc(locs: Iterable[Optional[Loc]]) -> Optional[Loc]:
    for loc in locs:
        if loc is not None:
            return loc
    return None
