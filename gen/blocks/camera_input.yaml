# A camera and its receiver in the PL (seed 003: camera-link cameras over LVDS, "the video data
# is pushed into a cross clock FIFO to sync to local clock domain"). The camera sends one 8-bit
# grey pixel per pixel-clock cycle during the active part of a line, then h_blank idle cycles,
# and v_blank idle lines after the last line of a frame. The stream from m_axis is the
# cross-clock FIFO: its config `depth` is the FIFO's, its reader runs on the PL clock, and a
# pixel arriving while the FIFO is full is lost (a camera cannot be held back): counted in LOST,
# report.json and the trace. TUSER marks a frame's first pixel and TLAST its last (the frame
# convention of this VP's streams).
type: camera_input
kind: peripheral
description: Camera (pixel clock, blanking, frames from image files) and its PL receiver; the stream it feeds is the cross-clock FIFO into the PL clock.
params:
  base: {type: address, required: true, description: register window base}
  clock: {type: frequency, default: 25MHz, min: 1MHz, max: 600MHz, description: "pixel clock: one pixel per cycle during the active part of a line"}
  width: {type: int, default: 640, min: 1, max: 8192, description: active pixels per line}
  height: {type: int, default: 480, min: 1, max: 8192, description: active lines per frame}
  h_blank: {type: int, default: 160, min: 0, max: 65535, description: pixel clocks of horizontal blanking after each line}
  v_blank: {type: int, default: 45, min: 0, max: 65535, description: lines (of width + h_blank clocks) of vertical blanking after each frame}
  frame_rate: {type: float, default: 0, min: 0, description: "frames per second; 0: back to back, clock / ((width + h_blank) x (height + v_blank)); a lower rate lengthens the vertical blanking"}
  frames: {type: string, required: true, description: "image files sent one per frame, comma-separated, in a cycle; each converted to 8-bit grey and resized to width x height as --load FILE@BUFFER:WxH does; a relative path is relative to the working directory"}
  sync_stages: {type: int, default: 2, min: 2, max: 4, description: flops of each pointer synchroniser of the cross-clock FIFO (its latency)}
checks:
  - {key: frame_rate, expr: "frame_rate * (width + h_blank) * (height + v_blank) <= clock",
     message: "frame rate {frame_rate} exceeds what the pixel clock allows with this blanking: clock / ((width + h_blank) x (height + v_blank))"}
streams:
  - {name: m_axis, dir: out, width: 8}
windows:
  - name: regs
    base: base
    size: 4KiB
    c_prefix: CAMIN
    reserved: raz_wi
    registers:
      - {name: CTRL, offset: 0x00, description: control, fields: [{name: ENABLE, bits: 0, description: "1 starts sending frames (the first at the write); 0 stops after the frame being sent, at once in the blanking"}]}
      - {name: STATUS, offset: 0x04, description: status, fields: [{name: RUNNING, bits: 0, access: ro, description: a frame is being sent}, {name: OVERFLOW, bits: 1, access: w1c, description: "sticky: a pixel was lost since this bit was last cleared"}]}
      - {name: FRAMES, offset: 0x08, description: frames sent since reset, fields: [{name: COUNT, bits: "31:0", access: ro}]}
      - {name: LOST, offset: 0x0C, description: "pixels lost since reset: they arrived while the cross-clock FIFO was full", fields: [{name: COUNT, bits: "31:0", access: ro}]}
      - {name: WIDTH, offset: 0x10, reset: width, description: active pixels per line (the instance's width), fields: [{name: VALUE, bits: "15:0", access: ro}]}
      - {name: HEIGHT, offset: 0x14, reset: height, description: active lines per frame (the instance's height), fields: [{name: VALUE, bits: "15:0", access: ro}]}
