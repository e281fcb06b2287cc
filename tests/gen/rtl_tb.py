"""Builds Icarus testbenches for the generated RTL, with expectations from the catalog.

The register-semantics model here mirrors models/common/register_bank.cpp
(rw/wo stored, w1c, w1s, tow, wo reads 0, rc cleared by a read, and the
per-field precedence of a hardware change in the cycle of a bus access), so
the RTL is checked against the same rules the VP uses.
"""
import os
import subprocess

from gen.testbench import master_tasks

OKAY, SLVERR, DECERR = 0, 2, 3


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
        mask = sum(0xFF << (8 * i) for i in range(4) if strb >> i & 1)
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


def unmapped_offset(model):
    used = {e["word"] for e in model["elements"]}
    word = 0
    while word in used:
        word += 1
    return word * 4


def register_ops(model):
    """(kind, offset, data, strb, expected, resp) steps exercising every element."""
    ops = []
    for e in model["elements"]:
        el = Element(e)
        off = e["offset"]
        ops.append(("rd", off, None, None, el.read(), OKAY))
        for data, strb in ((0xFFFFFFFF, 0xF), (0x0, 0xF), (0xA5A5A5A5, 0x5), (0xFFFFFFFF, 0xF)):
            el.write(data, strb)
            ops.append(("wr", off, data, strb, None, OKAY))
            ops.append(("rd", off, None, None, el.read(), OKAY))
        ops.append(("rd", off, None, None, el.read(), OKAY))       # rc bits now clear
    # An offset without a register: SLVERR, or OKAY where the catalog declares the window RAZ/WI.
    gap = unmapped_offset(model)
    resp = OKAY if model["window"].reserved == "raz_wi" else SLVERR
    ops.append(("wr", gap, 0xFFFFFFFF, 0xF, None, resp))
    ops.append(("rd", gap, None, None, 0, resp))
    return ops


def regs_testbench(model):
    aw, module = model["aw"], model["module"]
    conns = [f".s_axi_{n}({n})" for n in (
        "awaddr", "awvalid", "awready", "wdata", "wstrb", "wvalid", "wready", "bresp", "bvalid",
        "bready", "araddr", "arvalid", "arready", "rdata", "rresp", "rvalid", "rready")]
    for r in model["registers"]:
        n, w = r["name"], 32 * r["count"]
        conns += [f".{n}_hw_set({w}'d0)", f".{n}_hw_clr({w}'d0)", f".{n}_q()", f".{n}_wr()", f".{n}_rd()"]
    lines = []
    for kind, off, data, strb, exp, resp in register_ops(model):
        if kind == "wr":
            lines.append(f"        wr({aw}'h{off:X}, 32'h{data:08X}, 4'h{strb:X}, 2'd{resp});")
        else:
            lines.append(f"        rd({aw}'h{off:X}, 32'h{exp:08X}, 2'd{resp});")
    return f"""module tb;
    reg clk = 0, rstn = 0;
    always #5 clk = !clk;
{master_tasks('', aw)}
    {module} dut (.s_axi_aclk(clk), .s_axi_aresetn(rstn), {', '.join(conns)});
    initial begin
        repeat (3) @(negedge clk);
        rstn = 1;
{chr(10).join(lines)}
        if (errors == 0) $display("PASS");
        $finish;
    end
endmodule
"""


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


def same_cycle_testbench(model):
    """Drives <REG>_hw_set/_hw_clr from the <REG>_rd/_wr pulses (the cycle the
    element's bus access is accepted) and checks the read value and the result."""
    aw, module = model["aw"], model["module"]
    conns = [f".s_axi_{n}({n})" for n in (
        "awaddr", "awvalid", "awready", "wdata", "wstrb", "wvalid", "wready", "bresp", "bvalid",
        "bready", "araddr", "arvalid", "arready", "rdata", "rresp", "rvalid", "rready")]
    decl = []
    for r in model["registers"]:
        n, w, c = r["name"], 32 * r["count"], r["count"]
        decl.append(f"    reg  [{w - 1}:0] {n}_arm_set = 0, {n}_arm_clr = 0; wire [{c - 1}:0] {n}_wr, {n}_rd;")
        pulse = f"(|{n}_wr || |{n}_rd)"
        conns += [f".{n}_hw_set({pulse} ? {n}_arm_set : {w}'d0)", f".{n}_hw_clr({pulse} ? {n}_arm_clr : {w}'d0)",
                  f".{n}_q()", f".{n}_wr({n}_wr)", f".{n}_rd({n}_rd)"]
    lines = []
    for e, op, data, hw_set, hw_clr, got, after in same_cycle_ops(model):
        sl = f"[{32 * e['index'] + 31}:{32 * e['index']}]"
        lines.append(f"        {e['reg']}_arm_set{sl} = 32'h{hw_set:08X}; {e['reg']}_arm_clr{sl} = 32'h{hw_clr:08X};")
        if op == "rd":
            lines.append(f"        rd({aw}'h{e['offset']:X}, 32'h{got:08X}, 2'd0);")
        else:
            lines.append(f"        wr({aw}'h{e['offset']:X}, 32'h{data:08X}, 4'hF, 2'd0);")
        lines.append(f"        {e['reg']}_arm_set{sl} = 0; {e['reg']}_arm_clr{sl} = 0;")
        lines.append(f"        rd({aw}'h{e['offset']:X}, 32'h{after:08X}, 2'd0);")
    return f"""module tb;
    reg clk = 0, rstn = 0;
    always #5 clk = !clk;
{master_tasks('', aw)}
{chr(10).join(decl)}
    {module} dut (.s_axi_aclk(clk), .s_axi_aresetn(rstn), {', '.join(conns)});
    initial begin
        repeat (3) @(negedge clk);
        rstn = 1;
{chr(10).join(lines)}
        if (errors == 0) $display("PASS");
        $finish;
    end
endmodule
"""


def run_icarus(workdir, sources, top_text, timeout=120):
    """Compile with iverilog -g2005 and run; returns vvp's stdout."""
    tb = os.path.join(workdir, "tb.v")
    with open(tb, "w") as fh:
        fh.write(top_text)
    exe = os.path.join(workdir, "tb.vvp")
    subprocess.run(["iverilog", "-g2005", "-o", exe, "-s", "tb", tb, *sources], check=True,
                   capture_output=True, text=True)
    r = subprocess.run(["vvp", "-n", exe], capture_output=True, text=True, timeout=timeout)
    return r.stdout + r.stderr


def window_testbench(k, bits, depth, width, height, frames=2):
    """stereovp_window with random valid and enable; prints every consumed window."""
    return f"""module tb;
    reg clk = 0, rstn = 0, en = 0, in_valid = 0, clear = 0;
    reg [{bits - 1}:0] pixel = 0;
    integer n = 0, x = 0, y = 0, f = 0;
    wire out_valid, out_complete;
    wire [15:0] out_x, out_y;
    wire [{k * k * bits - 1}:0] win;
    always #5 clk = !clk;
    stereovp_window #(.K({k}), .BITS({bits}), .DEPTH({depth})) dut (.clk(clk), .rst_n(rstn), .en(en),
        .clear(clear), .width(16'd{width}), .in_valid(in_valid), .in_pixel(pixel), .out_valid(out_valid),
        .out_complete(out_complete), .out_x(out_x), .out_y(out_y), .out_window(win));
    always @(posedge clk) begin
        if (en && out_valid) $display("W %0d %0d %0d %h", out_x, out_y, out_complete, win);
        if (rstn && en && in_valid) n = n + 1;
    end
    always @(negedge clk) begin
        en = ($random & 3) != 0;
        x = n % {width}; y = (n / {width}) % {height}; f = n / ({width} * {height});
        in_valid = rstn && (n < {frames * width * height}) && (($random & 3) != 0);
        pixel = (f * 97 + y * 31 + x * 7 + 3) % {1 << bits};
    end
    initial begin
        repeat (3) @(negedge clk);
        rstn = 1;
        repeat ({frames * width * height * 8 + 100}) @(negedge clk);
        $finish;
    end
endmodule
"""


def window_model(k, bits, width, height, frames=2):
    """Expected (x, y, window) of every complete window, in raster order."""
    expected = []
    for f in range(frames):
        img = [[(f * 97 + y * 31 + x * 7 + 3) % (1 << bits) for x in range(width)] for y in range(height)]
        for y in range(height):
            for x in range(width):
                if x >= k - 1 and y >= k - 1:
                    win = 0
                    for r in range(k):
                        for c in range(k):
                            win |= img[y - k + 1 + r][x - k + 1 + c] << ((r * k + c) * bits)
                    expected.append((x, y, win))
    return expected
