"""The sweep's table: results.csv and results.parquet, one row per point in design order."""
from __future__ import annotations

import csv
import os
from typing import Any, Dict, List

from . import parquet
from .rows import columns


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def write(directory: str, rows: List[Dict[str, Any]]) -> List[str]:
    """Writes both files (each to a temporary name, then renamed); returns their paths."""
    names = columns(rows)
    csv_path = os.path.join(directory, "results.csv")
    with open(csv_path + ".tmp", "w", newline="", encoding="utf-8") as fh:
        out = csv.writer(fh, lineterminator="\n")
        out.writerow(names)
        for r in rows:
            out.writerow([_cell(r.get(n)) for n in names])
    os.replace(csv_path + ".tmp", csv_path)
    parquet_path = os.path.join(directory, "results.parquet")
    parquet.write(parquet_path + ".tmp", names, rows)
    os.replace(parquet_path + ".tmp", parquet_path)
    return [csv_path, parquet_path]


def read_csv(path: str) -> List[Dict[str, Any]]:
    """results.csv back as rows, numbers as numbers and empty cells as None."""
    with open(path, newline="", encoding="utf-8") as fh:
        return [{k: _number(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def _number(text: str) -> Any:
    if text == "":
        return None
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text
