# expect: 5:8: error: load: no such file: /nonexistent/left.pgm
# expect: 5:36: error: load: expected FILE@BUFFER[:WxH] (stereovp run --load)
base: {base}
firmware: {firmware}
load: [/nonexistent/left.pgm@left, left.pgm]
parameters: {clock: {set: components.hamming.clock, values: [100MHz]}}
