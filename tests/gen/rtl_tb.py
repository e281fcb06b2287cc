"""Builds Icarus testbenches for the generated RTL, with expectations from the catalog.

The register-semantics model here mirrors models/common/register_bank.cpp
(rw/wo stored, w1c, w1s, tow, wo reads 0, rc cleared by a read, and the
per-field precedence of a hardware change in the cycle of a bus access), so
the RTL is checked against the same rules the VP uses.
"""
import os
import subprocess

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


def master_tasks(prefix, aw):
    """AXI4-Lite master tasks wr/rd; signals change at negedge, readies sampled there."""
    p = prefix
    return f"""
    reg  [{aw - 1}:0] {p}awaddr, {p}araddr;
    reg         {p}awvalid = 0, {p}wvalid = 0, {p}bready = 0, {p}arvalid = 0, {p}rready = 0;
    reg  [31:0] {p}wdata;
    reg  [3:0]  {p}wstrb;
    wire        {p}awready, {p}wready, {p}bvalid, {p}arready, {p}rvalid;
    wire [1:0]  {p}bresp, {p}rresp;
    wire [31:0] {p}rdata;
    integer errors = 0;
    task wr(input [{aw - 1}:0] a, input [31:0] d, input [3:0] s, input [1:0] resp);
        reg aw_ok, w_ok;
        begin
            @(negedge clk); {p}awaddr = a; {p}awvalid = 1; {p}wdata = d; {p}wstrb = s; {p}wvalid = 1;
            aw_ok = 0; w_ok = 0;
            while (!(aw_ok && w_ok)) begin
                if ({p}awvalid && {p}awready) aw_ok = 1;
                if ({p}wvalid && {p}wready) w_ok = 1;
                @(negedge clk);
                if (aw_ok) {p}awvalid = 0;
                if (w_ok) {p}wvalid = 0;
            end
            {p}bready = 1;
            while (!{p}bvalid) @(negedge clk);
            if ({p}bresp !== resp) begin
                errors = errors + 1;
                $display("FAIL write %h: bresp %b, expected %b", a, {p}bresp, resp);
            end
            @(negedge clk); {p}bready = 0;
        end
    endtask
    task rd(input [{aw - 1}:0] a, input [31:0] expect_data, input [1:0] resp);
        begin
            @(negedge clk); {p}araddr = a; {p}arvalid = 1;
            while (!{p}arready) @(negedge clk);
            @(negedge clk); {p}arvalid = 0; {p}rready = 1;
            while (!{p}rvalid) @(negedge clk);
            if ({p}rdata !== expect_data || {p}rresp !== resp) begin
                errors = errors + 1;
                $display("FAIL read %h: %h/%b, expected %h/%b", a, {p}rdata, {p}rresp, expect_data, resp);
            end
            @(negedge clk); {p}rready = 0;
        end
    endtask
"""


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


def block_testbench(model, params, width, height, latency, lag=0, polled_frames=12):
    """ap_ctrl_hs + streams of one block: two frames, the second with back-pressure,
    then `polled_frames` back to back (AUTO_RESTART) while CTRL is read without a
    pause: every AP_DONE must reach a read, even one set in the cycle a read is accepted.
    The first output follows the first input after `lag` more input positions (the
    datapath's look-ahead) and LATENCY cycles."""
    aw, ins, outs = model["aw"], model["ins"], model["outs"]
    total = width * height
    p_text = ", ".join(f".{k.upper()}({v})" for k, v in params.items())
    decl, conns, checks = [], [], []
    for s in ins:
        n = s["name"]
        decl.append(f"    reg  [{s['width']}-1:0] {n}_tdata = 0; reg {n}_tvalid = 0; wire {n}_tready;")
        conns.append(f".{n}_tdata({n}_tdata), .{n}_tvalid({n}_tvalid), .{n}_tready({n}_tready), "
                     f".{n}_tlast(1'b0), .{n}_tuser(1'b0)")
    for i, s in enumerate(outs):
        n = s["name"]
        decl.append(f"    wire [{s['width']}-1:0] {n}_tdata; wire {n}_tvalid, {n}_tlast, {n}_tuser; "
                    f"reg {n}_tready = 1; integer n_out{i} = 0;")
        conns.append(f".{n}_tdata({n}_tdata), .{n}_tvalid({n}_tvalid), .{n}_tready({n}_tready), "
                     f".{n}_tlast({n}_tlast), .{n}_tuser({n}_tuser)")
        checks.append(f"""
        if ({n}_tvalid && {n}_tready) begin
            if ({n}_tlast !== ((n_out{i} % {width}) == {width - 1}) || {n}_tuser !== ((n_out{i} % {total}) == 0)) begin
                errors = errors + 1; $display("FAIL {n} beat %0d: tlast %b tuser %b", n_out{i}, {n}_tlast, {n}_tuser);
            end
            n_out{i} = n_out{i} + 1;
        end
        if ({n}_tvalid && first_out < 0) first_out = cycle;""")
    # A source block (no input stream) makes its own beats: count those.
    in_beat = f"{ins[0]['name']}_tvalid && {ins[0]['name']}_tready" if ins else "dut.beat_in"
    drive = "\n".join(f"            {s['name']}_tvalid = (n_in < n_goal) && (!noisy || ($random & 1));"
                      f" {s['name']}_tdata = n_in;" for s in ins)
    # All inputs are presented together, so only a common valid is meaningful.
    drive += "\n" + "\n".join(f"            {s['name']}_tvalid = {ins[0]['name']}_tvalid;" for s in ins[1:])
    backp = "\n".join(f"            {s['name']}_tready = !noisy || ($random & 1);" for s in outs)
    out_counts = " || ".join(f"n_out{i} !== n_goal" for i in range(len(outs)))
    return f"""module tb;
    reg clk = 0, rstn = 0;
    always #5 clk = !clk;
{master_tasks('', aw)}
{chr(10).join(decl)}
    wire irq;
    integer cycle = 0, n_in = 0, n_goal = 0, first_in = -1, first_out = -1, t, dones = 0;
    reg  [31:0] ctrl_v = 0;
    reg noisy = 0;
    {model['module']} #({p_text}) dut (.ap_clk(clk), .ap_rst_n(rstn), .interrupt(irq),
        .s_axi_control_awaddr(awaddr), .s_axi_control_awvalid(awvalid), .s_axi_control_awready(awready),
        .s_axi_control_wdata(wdata), .s_axi_control_wstrb(wstrb), .s_axi_control_wvalid(wvalid),
        .s_axi_control_wready(wready), .s_axi_control_bresp(bresp), .s_axi_control_bvalid(bvalid),
        .s_axi_control_bready(bready), .s_axi_control_araddr(araddr), .s_axi_control_arvalid(arvalid),
        .s_axi_control_arready(arready), .s_axi_control_rdata(rdata), .s_axi_control_rresp(rresp),
        .s_axi_control_rvalid(rvalid), .s_axi_control_rready(rready),
        {(',' + chr(10) + '        ').join(conns)});
    always @(posedge clk) begin
        cycle <= cycle + 1;
        if ({in_beat}) begin
            if (first_in < 0) first_in = cycle;
            n_in = n_in + 1;
        end
{''.join(checks)}
    end
    always @(negedge clk) begin
{drive}
{backp}
    end
    task rd_ctrl;                               // CTRL into ctrl_v; counts the AP_DONEs seen
        begin
            @(negedge clk); araddr = 0; arvalid = 1;
            while (!arready) @(negedge clk);
            @(negedge clk); arvalid = 0; rready = 1;
            while (!rvalid) @(negedge clk);
            ctrl_v = rdata;
            if (rdata[1]) dones = dones + 1;
            @(negedge clk); rready = 0;
        end
    endtask
    task wait_irq;
        begin
            t = 0;
            while (!irq && t < 20000) begin @(negedge clk); t = t + 1; end
            if (!irq) begin errors = errors + 1; $display("FAIL no interrupt"); end
        end
    endtask
    initial begin
        repeat (3) @(negedge clk);
        rstn = 1;
        rd(16'h0, 32'h4, 2'd0);                 // CTRL after reset: AP_IDLE
        wr(16'h10, {width}, 4'hF, 2'd0);        // WIDTH
        wr(16'h18, {height}, 4'hF, 2'd0);       // HEIGHT
        wr(16'h08, 32'h1, 4'hF, 2'd0);          // IER.AP_DONE
        wr(16'h04, 32'h1, 4'hF, 2'd0);          // GIE
        n_goal = {total};
        wr(16'h0, 32'h1, 4'hF, 2'd0);           // AP_START
        rd(16'h0, 32'h1, 2'd0);                 // busy; AP_START stays set until ap_ready
        wait_irq;
        if (first_out - first_in !== {lag + latency}) begin
            errors = errors + 1; $display("FAIL latency %0d, expected {lag + latency}", first_out - first_in);
        end
        if ({out_counts}) begin errors = errors + 1; $display("FAIL output count"); end
        rd(16'h0, 32'hE, 2'd0);                 // AP_DONE | AP_IDLE | AP_READY
        rd(16'h0, 32'hC, 2'd0);                 // AP_DONE cleared by the read
        rd(16'h0C, 32'h1, 2'd0);                // ISR.AP_DONE
        wr(16'h0C, 32'h1, 4'hF, 2'd0);          // toggle it off
        rd(16'h0C, 32'h0, 2'd0);
        rd(16'h0, 32'hC, 2'd0);                 // AP_START cleared itself at ap_ready
        if (irq !== 1'b0) begin errors = errors + 1; $display("FAIL irq still high"); end
        noisy = 1;                              // second frame: random valid/ready gaps
        n_goal = {2 * total};
        wr(16'h0, 32'h1, 4'hF, 2'd0);
        wait_irq;
        if ({out_counts}) begin errors = errors + 1; $display("FAIL output count, frame 2"); end
        rd(16'h400, 32'h0, 2'd2);               // unmapped offset: SLVERR, reads 0
        rd(16'h0, 32'hE, 2'd0);                 // frame 2's AP_DONE, read away
        n_goal = {(3 + polled_frames) * total};     // one frame more for the one in flight at the stop
        wr(16'h0, 32'h81, 4'hF, 2'd0);          // AP_START | AUTO_RESTART
        while (n_out0 < {(2 + polled_frames) * total}) rd_ctrl;
        wr(16'h0, 32'h0, 4'hF, 2'd0);           // stop after the frame in flight
        t = 0;
        while (!ctrl_v[2] && t < 20000) begin rd_ctrl; t = t + 1; end
        if (!ctrl_v[2] || dones !== n_out0 / {total} - 2) begin
            errors = errors + 1;
            $display("FAIL %0d AP_DONE read for %0d frames", dones, n_out0 / {total} - 2);
        end
        if (errors == 0) $display("PASS");
        $finish;
    end
endmodule
"""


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
