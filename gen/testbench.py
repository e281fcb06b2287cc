"""Self-checking Icarus testbench of one hls block instance (tb/<instance>_tb.v).

The bench drives the block's AXI4-Lite control and its streams: two frames, the
second with random valid gaps and output back-pressure, then frames back to
back (AUTO_RESTART) while CTRL is polled. It checks AP_IDLE, AP_START
self-clearing at ap_ready, AP_DONE clear-on-read (every AP_DONE reaches a read),
ISR toggle-on-write, the interrupt, tlast/tuser framing, the output beat
counts, SLVERR at an unmapped offset and the first-output latency (LATENCY plus
the datapath's look-ahead), and prints PASS or FAIL lines. tests/gen runs these
benches on every block type.
"""
from __future__ import annotations

from typing import Any, Dict

from .catalog import Block

# A small frame keeps a bench at a few seconds under Icarus; framing, latency
# and the control handshakes do not depend on the size.
TB_WIDTH, TB_HEIGHT = 8, 6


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


def datapath_lag(block: Block, comp: Dict[str, Any], width: int) -> int:
    """Input positions a datapath must see beyond a pixel before its output, on top
    of LATENCY: the window's R rows and R columns below and right of it
    (models/kernels/window.h). The Hamming correlation's D codes of look-ahead are
    part of its catalog latency (max_disparity + 1 + ...); the others have none."""
    if block.rtl_datapath in ("mean_filter", "census_transform", "median_filter"):
        r = comp["window"] // 2
        return r * width + r
    return 0


def instance_testbench(block: Block, comp: Dict[str, Any], source: str, core: str) -> str:
    """The bench of one resolved instance, with its parameters and latency; `core`
    is the VLNV of the instance's FuseSoC core."""
    from .generators.rtl import skeleton_model   # here: gen.generators imports this module
    model = skeleton_model(block)
    params = {p["param"]: comp[p["param"]] for p in model["params"]}
    body = block_testbench(model, params, TB_WIDTH, TB_HEIGHT, comp["latency"],
                           lag=datapath_lag(block, comp, TB_WIDTH))
    return (f"// Generated by `python3 -m gen` from {source}. Do not edit.\n"
            f"// Self-checking testbench of {comp['name']} ({block.type}): prints PASS, or FAIL lines.\n"
            f"// Run: iverilog -g2005 -s tb -o tb.vvp tb/{comp['name']}_tb.v $(sed 's|^|rtl/|' rtl/files.f) && vvp -n tb.vvp\n"
            f"// (or: fusesoc run --target sim {core}).\n" + body)
