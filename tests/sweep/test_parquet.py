"""results.parquet read back by a reader written here from the format spec
(parquet.thrift, Thrift compact protocol), and by pyarrow where installed."""
import math
import random
import struct

import pytest

from gen.sweep import parquet

# --- an independent Thrift compact-protocol decoder (generic: no Parquet structs) ---


class Reader:
    def __init__(self, data, pos=0):
        self.data, self.pos = data, pos

    def byte(self):
        b = self.data[self.pos]
        self.pos += 1
        return b

    def varint(self):
        shift = value = 0
        while True:
            b = self.byte()
            value |= (b & 0x7F) << shift
            shift += 7
            if not b & 0x80:
                return value

    def zigzag(self):
        n = self.varint()
        return (n >> 1) ^ -(n & 1)

    def value(self, t):
        if t in (1, 2):
            return t == 1
        if t == 3:
            return self.byte()
        if t in (4, 5, 6):
            return self.zigzag()
        if t == 7:
            v = struct.unpack_from("<d", self.data, self.pos)[0]
            self.pos += 8
            return v
        if t == 8:
            n = self.varint()
            v = bytes(self.data[self.pos:self.pos + n])
            self.pos += n
            return v
        if t in (9, 10):
            head = self.byte()
            n, et = head >> 4, head & 0x0F
            if n == 15:
                n = self.varint()
            return [self.value(et) for _ in range(n)]
        if t == 12:
            return self.struct()
        raise ValueError(f"thrift type {t}")

    def struct(self):
        fields, last = {}, 0
        while True:
            head = self.byte()
            if head == 0:
                return fields
            delta, t = head >> 4, head & 0x0F
            fid = last + delta if delta else self.zigzag()
            fields[fid] = self.value(t)
            last = fid


def read_parquet(path):
    """{column: [values]} from a file of PLAIN, uncompressed v1 pages."""
    data = open(path, "rb").read()
    assert data[:4] == b"PAR1" and data[-4:] == b"PAR1"
    size = struct.unpack_from("<I", data, len(data) - 8)[0]
    meta = Reader(data, len(data) - 8 - size).struct()
    schema = meta[2]
    assert schema[0][4] == b"schema" and schema[0][5] == len(schema) - 1
    rows = meta[3]
    out = {}
    for element, chunk in zip(schema[1:], meta[4][0][1]):
        name, ptype = element[4].decode(), element[1]
        cmeta = chunk[3]
        assert cmeta[1] == ptype and cmeta[4] == 0 and cmeta[3] == [element[4]]
        r = Reader(data, cmeta[9])
        header = r.struct()
        assert header[1] == 0 and header[5][2] == 0        # DATA_PAGE, PLAIN
        n = header[5][1]
        assert n == rows
        start = r.pos
        levels_len = struct.unpack_from("<I", data, start)[0]
        lr, levels = Reader(data, start + 4), []
        while lr.pos < start + 4 + levels_len:
            head = lr.varint()
            assert head & 1 == 0                           # RLE run
            levels += [lr.byte()] * (head >> 1)
        pos = start + 4 + levels_len
        values = []
        for level in levels[:n]:
            if not level:
                values.append(None)
            elif ptype == 2:
                values.append(struct.unpack_from("<q", data, pos)[0]); pos += 8
            elif ptype == 5:
                values.append(struct.unpack_from("<d", data, pos)[0]); pos += 8
            else:
                length = struct.unpack_from("<I", data, pos)[0]
                values.append(data[pos + 4:pos + 4 + length].decode()); pos += 4 + length
        assert pos == start + header[2]
        out[name] = values
    return out


ROWS = [{"point": "a", "fps": 101.5, "lut": 5000, "status": "ok", "bottleneck": ""},
        {"point": "b", "fps": None, "lut": None, "status": "invalid", "error": "x:1:2: error: é"}] + \
       [{"point": f"r{i}", "fps": random.Random(i).random() * 300, "lut": i * 17, "status": "ok"}
        for i in range(40)]
COLUMNS = ["point", "fps", "lut", "status", "bottleneck", "error"]


def test_own_reader_gets_every_value_back(tmp_path):
    path = tmp_path / "t.parquet"
    parquet.write(str(path), COLUMNS, ROWS)
    table = read_parquet(path)
    assert list(table) == COLUMNS
    for name in COLUMNS:
        assert table[name] == [r.get(name) for r in ROWS], name


def test_mixed_int_and_float_column_is_double(tmp_path):
    path = tmp_path / "t.parquet"
    parquet.write(str(path), ["x"], [{"x": 1}, {"x": 2.5}, {"x": None}])
    assert read_parquet(path)["x"] == [1.0, 2.5, None]


def test_pyarrow_reads_it_where_installed(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    path = tmp_path / "t.parquet"
    parquet.write(str(path), COLUMNS, ROWS)
    table = pq.read_table(str(path)).to_pydict()
    for name in COLUMNS:
        got, want = table[name], [r.get(name) for r in ROWS]
        assert all((g is None and w is None) or g == w or (isinstance(w, float) and math.isclose(g, w))
                   for g, w in zip(got, want)), name
