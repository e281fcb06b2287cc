# On-chip SRAM (ZynqMP OCM). A memory: no register map, one region.
type: sram
kind: memory
description: On-chip SRAM with a fixed access latency.
params:
  base: {type: address, required: true, description: first byte of the region}
  size: {type: size, required: true, min: 4KiB, max: 64MiB, multiple_of: 4096, description: capacity}
  latency: {type: time, default: 10ns, min: 0, max: 1us, description: access latency}
windows:
  - {name: mem, base: base, size: size, memory: OCM}
