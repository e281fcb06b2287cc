"""A minimal Apache Parquet writer: enough for a sweep's table, no pyarrow.

Debian 12 packages no Parquet library for Python, so the table is written
here: one row group, one uncompressed v1 data page per column, PLAIN values,
every column OPTIONAL (definition levels in the RLE hybrid encoding mark the
missing values), INT64, DOUBLE and UTF-8 BYTE_ARRAY columns, metadata in the
Thrift compact protocol as parquet.thrift defines it.  pyarrow, pandas,
DuckDB and Spark read it.
"""
from __future__ import annotations

import struct
from typing import Any, Dict, List, Sequence

MAGIC = b"PAR1"
# parquet.thrift enums
INT64, DOUBLE, BYTE_ARRAY = 2, 5, 6
OPTIONAL = 1
UTF8 = 0
PLAIN, RLE = 0, 3
UNCOMPRESSED = 0
DATA_PAGE = 0
# Thrift compact protocol field types
_I32, _I64, _BINARY, _LIST, _STRUCT = 5, 6, 8, 9, 12


def _varint(n: int) -> bytes:
    out = bytearray()
    while True:
        byte = n & 0x7F
        n >>= 7
        if n:
            out.append(byte | 0x80)
        else:
            out.append(byte)
            return bytes(out)


def _zigzag(n: int) -> int:
    return (n << 1) ^ (n >> 63)


class _Struct:
    """Fields of one Thrift struct, written in increasing id order."""

    def __init__(self) -> None:
        self.buf = bytearray()
        self.last = 0

    def _header(self, fid: int, ftype: int) -> None:
        delta = fid - self.last
        if 0 < delta <= 15:
            self.buf.append((delta << 4) | ftype)
        else:
            self.buf.append(ftype)
            self.buf += _varint(_zigzag(fid))
        self.last = fid

    def i32(self, fid: int, v: int) -> "_Struct":
        self._header(fid, _I32)
        self.buf += _varint(_zigzag(v))
        return self

    def i64(self, fid: int, v: int) -> "_Struct":
        self._header(fid, _I64)
        self.buf += _varint(_zigzag(v))
        return self

    def string(self, fid: int, v: str) -> "_Struct":
        data = v.encode("utf-8")
        self._header(fid, _BINARY)
        self.buf += _varint(len(data)) + data
        return self

    def struct(self, fid: int, v: "_Struct") -> "_Struct":
        self._header(fid, _STRUCT)
        self.buf += v.bytes()
        return self

    def list(self, fid: int, etype: int, items: Sequence[Any]) -> "_Struct":
        self._header(fid, _LIST)
        n = len(items)
        self.buf.append((n << 4) | etype if n < 15 else 0xF0 | etype)
        if n >= 15:
            self.buf += _varint(n)
        for item in items:
            if etype == _STRUCT:
                self.buf += item.bytes()
            elif etype == _BINARY:
                data = item.encode("utf-8")
                self.buf += _varint(len(data)) + data
            else:
                self.buf += _varint(_zigzag(item))
        return self

    def bytes(self) -> bytes:
        return bytes(self.buf) + b"\x00"


def column_type(values: Sequence[Any]) -> int:
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        return INT64
    if present and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return DOUBLE
    return BYTE_ARRAY


def _plain(ptype: int, values: Sequence[Any]) -> bytes:
    if ptype == INT64:
        return struct.pack(f"<{len(values)}q", *values)
    if ptype == DOUBLE:
        return struct.pack(f"<{len(values)}d", *[float(v) for v in values])
    out = bytearray()
    for v in values:
        data = (("true" if v else "false") if isinstance(v, bool) else str(v)).encode("utf-8")
        out += struct.pack("<I", len(data)) + data
    return bytes(out)


def _definition_levels(values: Sequence[Any]) -> bytes:
    """Bit width 1, RLE runs only, 4-byte length prefix (data page v1)."""
    runs = bytearray()
    i = 0
    while i < len(values):
        level = values[i] is not None
        j = i
        while j < len(values) and (values[j] is not None) == level:
            j += 1
        runs += _varint((j - i) << 1) + bytes([int(level)])
        i = j
    return struct.pack("<I", len(runs)) + bytes(runs)


def write(path: str, columns: List[str], rows: List[Dict[str, Any]]) -> None:
    body = bytearray(MAGIC)
    chunks, schema = [], [_Struct().string(4, "schema").i32(5, len(columns))]
    for name in columns:
        values = [r.get(name) for r in rows]
        ptype = column_type(values)
        element = _Struct().i32(1, ptype).i32(3, OPTIONAL).string(4, name)
        schema.append(element.i32(6, UTF8) if ptype == BYTE_ARRAY else element)
        data = _definition_levels(values) + _plain(ptype, [v for v in values if v is not None])
        page = _Struct().i32(1, DATA_PAGE).i32(2, len(data)).i32(3, len(data)).struct(
            5, _Struct().i32(1, len(values)).i32(2, PLAIN).i32(3, RLE).i32(4, RLE)).bytes()
        offset = len(body)
        body += page + data
        size = len(page) + len(data)
        meta = (_Struct().i32(1, ptype).list(2, _I32, [PLAIN, RLE]).list(3, _BINARY, [name])
                .i32(4, UNCOMPRESSED).i64(5, len(values)).i64(6, size).i64(7, size).i64(9, offset))
        chunks.append((_Struct().i64(2, offset).struct(3, meta), size))
    group = (_Struct().list(1, _STRUCT, [c for c, _ in chunks]).i64(2, sum(s for _, s in chunks))
             .i64(3, len(rows)))
    footer = (_Struct().i32(1, 1).list(2, _STRUCT, schema).i64(3, len(rows)).list(4, _STRUCT, [group])
              .string(6, "stereovp sweep")).bytes()
    body += footer + struct.pack("<I", len(footer)) + MAGIC
    with open(path, "wb") as fh:
        fh.write(bytes(body))
