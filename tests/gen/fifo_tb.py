"""Icarus benches of the stream FIFOs of pl_top (stereovp_axis_fifo and
stereovp_axis_async_fifo), self-checking.

The producer sends beat i = (data (i*37+11) mod 2^WIDTH, tlast at i%7 == 6, tuser
at i%13 == 0) and the consumer expects beat i next, so a lost, duplicated or
reordered beat is a mismatch. Phases: random tvalid/tready; both sides always
ready (the slower side, or both on one clock, must move a beat every cycle);
the consumer stalled (the FIFO must take exactly its capacity, DEPTH, or DEPTH + 1
for the asynchronous FIFO whose output register holds a beat beyond its DEPTH
words); then a random drain. The asynchronous bench also checks that each Gray
pointer changes one bit per step.
"""


def fifo_testbench(module, depth, width, s_half_ps, m_half_ps, p_valid, p_ready, beats=4000, seed=1,
                   full_rate=True):
    asynchronous = module == "stereovp_axis_async_fifo"
    capacity = depth + 1 if asynchronous else depth
    slow_is_m = m_half_ps >= s_half_ps
    clocks = (".s_clk(s_clk), .s_rst_n(rst_n), .m_clk(m_clk), .m_rst_n(rst_n)," if asynchronous
              else ".clk(s_clk), .rst_n(rst_n),")
    m_clock = "m_clk" if asynchronous else "s_clk"
    gray = ""
    if asynchronous:
        gray = """
    reg [$clog2(DEPTH):0] wg_prev = 0, rg_prev = 0;
    always @(dut.wgray) begin
        if (rst_n && ones(dut.wgray ^ wg_prev) != 1) begin
            errors = errors + 1; $display("FAIL write Gray pointer %b -> %b", wg_prev, dut.wgray);
        end
        wg_prev = dut.wgray; gray_steps = gray_steps + rst_n;
    end
    always @(dut.rgray) begin
        if (rst_n && ones(dut.rgray ^ rg_prev) != 1) begin
            errors = errors + 1; $display("FAIL read Gray pointer %b -> %b", rg_prev, dut.rgray);
        end
        rg_prev = dut.rgray; gray_steps = gray_steps + rst_n;
    end"""
    slow = "m_clk" if (asynchronous and slow_is_m) else "s_clk"
    # On one clock both sides must move a beat every cycle; across two, the slower side.
    check_push = "1" if not asynchronous or slow == "s_clk" else "0"
    check_pop = "1" if not asynchronous or slow == "m_clk" else "0"
    return f"""`timescale 1ps/1ps
module tb;
    localparam integer DEPTH = {depth}, WIDTH = {width}, N = {beats}, CAPACITY = {capacity};
    reg s_clk = 0, m_clk = 0, rst_n = 0;
    always #{s_half_ps} s_clk = !s_clk;
    always #{m_half_ps} m_clk = !m_clk;
    reg  [WIDTH-1:0] s_tdata = 0;
    reg              s_tvalid = 0, s_tlast = 0, s_tuser = 0, m_tready = 0;
    wire [WIDTH-1:0] m_tdata;
    wire             s_tready, m_tvalid, m_tlast, m_tuser;
    integer sent = 0, got = 0, errors = 0, seed_s = {seed}, seed_m = {seed * 7 + 3}, gray_steps = 0;
    integer mode = 0, measuring = 0, push_bubbles = 0, pop_bubbles = 0, cycles = 0;
    {module} #(.DEPTH(DEPTH), .WIDTH(WIDTH)) dut ({clocks}
        .s_axis_tdata(s_tdata), .s_axis_tvalid(s_tvalid), .s_axis_tready(s_tready),
        .s_axis_tlast(s_tlast), .s_axis_tuser(s_tuser),
        .m_axis_tdata(m_tdata), .m_axis_tvalid(m_tvalid), .m_axis_tready(m_tready),
        .m_axis_tlast(m_tlast), .m_axis_tuser(m_tuser));

    function [WIDTH+1:0] beat(input integer i);
        reg [31:0] d;
        begin
            d = i * 37 + 11;
            beat = {{i % 13 == 0, i % 7 == 6, d[WIDTH-1:0]}};
        end
    endfunction
    function integer ones(input [31:0] v);
        integer k;
        begin
            ones = 0;
            for (k = 0; k < 32; k = k + 1)
                ones = ones + v[k];
        end
    endfunction

    // Producer (s_clk): a beat stays offered until taken.
    always @(posedge s_clk) if (rst_n) begin
        if (measuring && {check_push} && !(s_tvalid && s_tready)) push_bubbles = push_bubbles + 1;
        if (s_tvalid && s_tready) sent = sent + 1;
        if (!s_tvalid || s_tready) begin
            if (sent < N && (mode != 0 || ($unsigned($random(seed_s)) % 100) < {p_valid})) begin
                s_tvalid <= 1'b1;
                {{s_tuser, s_tlast, s_tdata}} <= beat(sent);
            end else begin
                s_tvalid <= 1'b0;
            end
        end
    end
    // Consumer ({m_clock}): checks every beat against its index.
    always @(posedge {m_clock}) if (rst_n) begin
        if (measuring && {check_pop} && !(m_tvalid && m_tready))
            pop_bubbles = pop_bubbles + 1;
        if (m_tvalid && m_tready) begin
            if ({{m_tuser, m_tlast, m_tdata}} !== beat(got)) begin
                errors = errors + 1;
                if (errors < 10) $display("FAIL beat %0d: %h, expected %h", got, {{m_tuser, m_tlast, m_tdata}}, beat(got));
            end
            got = got + 1;
        end
        if (sent - got > CAPACITY) begin
            errors = errors + 1; $display("FAIL %0d beats inside a FIFO of %0d", sent - got, CAPACITY);
        end
        m_tready <= mode == 1 || (mode == 0 && ($unsigned($random(seed_m)) % 100) < {p_ready});
    end
{gray}
    initial begin
        repeat (3) @(negedge s_clk);
        repeat (3) @(negedge m_clk);
        rst_n = 1;
        wait (got >= N / 2);
        mode = 1;                                   // both sides always ready
        repeat (4 * DEPTH + 20) @(negedge {slow});
        measuring = 1;
        repeat (300) @(negedge {slow});
        measuring = 0;
        if ({"1" if full_rate else "0"} && (push_bubbles != 0 || pop_bubbles != 0)) begin
            errors = errors + 1;
            $display("FAIL not one beat per {slow} cycle: %0d push and %0d pop bubbles in 300", push_bubbles, pop_bubbles);
        end
        mode = 2;                                   // consumer stalled: fill up
        repeat (4 * DEPTH + 20) @(negedge s_clk);
        repeat (8) @(negedge m_clk);
        if (sent - got != CAPACITY) begin
            errors = errors + 1; $display("FAIL full at %0d beats, expected %0d", sent - got, CAPACITY);
        end
        mode = 0;
        wait (got == N);
        repeat (20) @(negedge m_clk);
        repeat (20) @(negedge s_clk);
        if (sent != N || got != N || m_tvalid) begin
            errors = errors + 1; $display("FAIL after the drain: sent %0d, got %0d, tvalid %b", sent, got, m_tvalid);
        end
        $display("beats %0d gray_steps %0d push_bubbles %0d pop_bubbles %0d", got, gray_steps, push_bubbles, pop_bubbles);
        if (errors == 0) $display("PASS");
        $finish;
    end
    initial begin
        #({beats} * 200 * {max(s_half_ps, m_half_ps)});
        $display("FAIL timeout: sent %0d, got %0d", sent, got);
        $finish;
    end
endmodule
"""
