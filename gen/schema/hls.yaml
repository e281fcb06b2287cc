# What every `kind: hls` catalog entry gets implicitly: the Vitis HLS
# s_axi_control layout (ap_ctrl_hs, UG1399 "S_AXILITE Control Register Map")
# and the parameters every streaming block has.  Block entries list only their
# own parameters and registers; the catalog loader merges this file in front.
params:
  base: {type: address, required: true, description: s_axi_control window base}
  irq: {type: irq, description: "interrupt output (ap_done/ap_ready via IER) GIC ID; optional"}
  clock: {type: frequency, default: 100MHz, min: 1MHz, max: 1GHz, description: ap_clk}
  ii: {type: int, default: 1, min: 1, max: 4096, description: "initiation interval: cycles per pixel"}
  max_width: {type: int, default: 1920, min: 16, max: 8192, description: widest image (line buffer depth)}
  max_height: {type: int, default: 1080, min: 16, max: 8192, description: tallest image}
  implementation: {type: enum, values: [tlm, rtl], default: tlm, description: "what the VP runs: the TLM model (kernel + timing model) or the Verilated generated RTL (types with an RTL datapath, built into the binary: STEREOVP_RTL_CONFIGS)"}
interrupts:
  - {name: irq, param: irq}
window:
  name: regs
  base: base
  size: 64KiB
# Block-specific registers follow from `param_base` at `param_stride` bytes,
# in the order the entry lists them (Vitis HLS puts each scalar argument in
# its own 8-byte slot).
param_base: 0x10
param_stride: 8
registers:
  - name: CTRL
    offset: 0x00
    reset: 0x4
    description: ap_ctrl_hs block-level handshake
    fields:
      - {name: AP_START, bits: 0, access: rw, description: "write 1 to start; SELF-CLEARS at ap_ready (the last input pixel of the frame taken) unless AUTO_RESTART"}
      - {name: AP_DONE, bits: 1, access: rc, description: "set when a frame completes; cleared by reading CTRL"}
      - {name: AP_IDLE, bits: 2, access: ro, description: "1 while not processing"}
      - {name: AP_READY, bits: 3, access: ro, description: "1 when the block can accept a new start"}
      - {name: AUTO_RESTART, bits: 7, access: rw, description: "restart automatically after each frame"}
  - name: GIE
    offset: 0x04
    description: global interrupt enable
    fields: [{name: ENABLE, bits: 0}]
  - name: IER
    offset: 0x08
    description: interrupt enable
    fields: [{name: AP_DONE, bits: 0}, {name: AP_READY, bits: 1}]
  - name: ISR
    offset: 0x0C
    access: tow
    description: interrupt status (toggle on write 1)
    fields: [{name: AP_DONE, bits: 0}, {name: AP_READY, bits: 1}]
# Runtime image size; first two parameter slots of every block.
leading_registers:
  - {name: WIDTH, description: image width in pixels (<= max_width), fields: [{name: VALUE, bits: "15:0"}]}
  - {name: HEIGHT, description: image height in lines (<= max_height), fields: [{name: VALUE, bits: "15:0"}]}
