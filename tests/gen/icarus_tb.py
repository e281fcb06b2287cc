"""Icarus helpers of the RTL tests that are not generated benches: compiling and
running a Verilog top (the pl_top decoder, with an AXI4-Lite master's tasks), and
the sliding window generator's bench with its Python model."""
import os
import subprocess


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


def master_tasks(aw):
    """AXI4-Lite master tasks wr/rd; signals change at negedge, readies sampled there."""
    return f"""
    reg  [{aw - 1}:0] awaddr, araddr;
    reg         awvalid = 0, wvalid = 0, bready = 0, arvalid = 0, rready = 0;
    reg  [31:0] wdata;
    reg  [3:0]  wstrb;
    wire        awready, wready, bvalid, arready, rvalid;
    wire [1:0]  bresp, rresp;
    wire [31:0] rdata;
    integer errors = 0;
    task wr(input [{aw - 1}:0] a, input [31:0] d, input [3:0] s, input [1:0] resp);
        reg aw_ok, w_ok;
        begin
            @(negedge clk); awaddr = a; awvalid = 1; wdata = d; wstrb = s; wvalid = 1;
            aw_ok = 0; w_ok = 0;
            while (!(aw_ok && w_ok)) begin
                if (awvalid && awready) aw_ok = 1;
                if (wvalid && wready) w_ok = 1;
                @(negedge clk);
                if (aw_ok) awvalid = 0;
                if (w_ok) wvalid = 0;
            end
            bready = 1;
            while (!bvalid) @(negedge clk);
            if (bresp !== resp) begin
                errors = errors + 1;
                $display("FAIL write %h: bresp %b, expected %b", a, bresp, resp);
            end
            @(negedge clk); bready = 0;
        end
    endtask
    task rd(input [{aw - 1}:0] a, input [31:0] expect_data, input [1:0] resp);
        begin
            @(negedge clk); araddr = a; arvalid = 1;
            while (!arready) @(negedge clk);
            @(negedge clk); arvalid = 0; rready = 1;
            while (!rvalid) @(negedge clk);
            if (rdata !== expect_data || rresp !== resp) begin
                errors = errors + 1;
                $display("FAIL read %h: %h/%b, expected %h/%b", a, rdata, rresp, expect_data, resp);
            end
            @(negedge clk); rready = 0;
        end
    endtask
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
