"""The register semantics of the catalog, as the benches expect them.

Mirrors models/common/register_bank.cpp: rw/wo stored, w1c, w1s, tow, wo reads
0, rc cleared by a read, and the per-field precedence of a hardware change in
the cycle of a bus access. An element is the JSON-able dict the generator
writes into each bench (gen/generators/cocotb_benches.py: reset, owned and the
access masks), so the RTL is checked against the catalog, never against itself.
"""

OKAY, SLVERR, DECERR = 0, 2, 3

# Writes of one register step: (data, byte strobe). Strobes are contiguous byte
# ranges, the transfers an AXI4-Lite master makes of a narrow write.
WRITE_STEPS = ((0xFFFFFFFF, 0xF), (0x0, 0xF), (0xA5A5A5A5, 0x1), (0xA5A5A5A5, 0x4),
               (0x5A5A5A5A, 0x6), (0xFFFFFFFF, 0xF))


def strobe_mask(strb):
    return sum(0xFF << (8 * i) for i in range(4) if strb >> i & 1)


class Element:
    """Python model of one register element."""

    def __init__(self, e):
        self.e = e
        self.v = e["reset"] & e["owned"]

    def read(self):
        value = self.v & ~self.e["wo"] & self.e["owned"] & 0xFFFFFFFF
        self.v &= ~self.e["rc"]
        return value

    def write(self, data, strb=0xF):
        self.v = self._bus(self.v, data, strb) & self.e["owned"] & 0xFFFFFFFF

    def _bus(self, v, data, strb):
        e = self.e
        mask = strobe_mask(strb)
        bits = data & mask
        v = (v & ~(e["store"] & mask)) | (bits & e["store"])
        v &= ~(bits & e["w1c"])
        v |= bits & e["w1s"]
        return v ^ (bits & e["tow"])

    def same_cycle(self, op, hw_set, hw_clr, data=0, strb=0xF):
        """One bus access `op` ("rd" or "wr") with a hardware set/clear in the same
        cycle; returns what a read returns (the value before the cycle)."""
        e, v = self.e, self.v
        before = v & ~e["wo"] & e["owned"]

        def access(x):
            x = self._bus(x, data, strb) if op == "wr" else x
            return x & ~e["rc"] if op == "rd" else x

        sw = access((v & ~hw_clr) | hw_set)           # software first: hardware, then the bus
        hw = (access(v) & ~hw_clr) | hw_set           # hardware first: the bus, then hardware
        self.v = ((sw & ~e["hw_first"]) | (hw & e["hw_first"])) & e["owned"] & 0xFFFFFFFF
        return before if op == "rd" else None


def unmapped_offset(elements):
    """The lowest word offset without a register."""
    used = {e["offset"] // 4 for e in elements}
    word = 0
    while word in used:
        word += 1
    return word * 4


def register_ops(model):
    """(kind, offset, data, strb, expected read, resp) steps exercising every element:
    the reset value, then each write step followed by a read, then a second read
    (rc bits now clear); then an offset without a register: SLVERR, or OKAY where
    the catalog declares the window RAZ/WI."""
    ops = []
    for e in model["elements"]:
        el = Element(e)
        off = e["offset"]
        ops.append(("rd", off, None, None, el.read(), OKAY))
        for data, strb in WRITE_STEPS:
            el.write(data, strb)
            ops.append(("wr", off, data, strb, None, OKAY))
            ops.append(("rd", off, None, None, el.read(), OKAY))
        ops.append(("rd", off, None, None, el.read(), OKAY))
    gap = unmapped_offset(model["elements"])
    resp = OKAY if model["raz_wi"] else SLVERR
    ops.append(("wr", gap, 0xFFFFFFFF, 0xF, None, resp))
    ops.append(("rd", gap, None, None, 0, resp))
    return ops


def same_cycle_ops(model):
    """(element, op, data, hw_set, hw_clr, read value or None, value after) for every
    element: a read and writes of ones and of zeros, each with every owned bit set,
    then cleared, by hardware in the cycle the access is accepted."""
    steps = []
    for e in model["elements"]:
        el = Element(e)
        for op, data in (("rd", 0), ("wr", 0xFFFFFFFF), ("wr", 0)):
            for hw_set, hw_clr in ((e["owned"], 0), (0, e["owned"])):
                got = el.same_cycle(op, hw_set, hw_clr, data)
                steps.append((e, op, data, hw_set, hw_clr, got, el.read()))
    return steps
