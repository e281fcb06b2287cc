# DDR4 controller + memory (ZynqMP DDRC). A memory: no register map, one region.
type: ddr4
kind: memory
description: DDR4 memory behind the PS DDR controller; timing only (peak = transfer_rate x data_width / 8).
params:
  base: {type: address, required: true, description: first byte of the region}
  size: {type: size, required: true, min: 4KiB, max: 1TiB, multiple_of: 4096, description: capacity}
  transfer_rate: {type: transfer_rate, default: 2400MT/s, min: 100MT/s, max: 6400MT/s, description: data transfers per second per pin}
  data_width: {type: int, default: 64, min: 8, max: 128, pow2: true, description: DRAM bus width in bits}
  efficiency: {type: float, default: 0.8, min: 0, min_exclusive: true, max: 1, description: fraction of peak bandwidth achieved}
  latency: {type: time, default: 50ns, min: 0, max: 10us, description: access latency added to every burst}
  arbitration: {type: enum, values: [round_robin, priority], default: round_robin, description: how concurrent masters share the controller}
windows:
  - {name: mem, base: base, size: size, memory: DDR}
