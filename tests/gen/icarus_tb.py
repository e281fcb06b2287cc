"""Icarus helpers of the RTL tests that are not generated benches: compiling and
running a Verilog top (the pl_top decoder), and the sliding
window generator's bench with its Python model."""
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
