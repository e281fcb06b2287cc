# Arm GIC-400 (CoreLink, GICv2): distributor and CPU interface windows.
# Offsets and names from the GICv2 architecture spec (IHI 0048B) as used by UG1087 (ACPU_GIC).
type: gic400
kind: peripheral
description: GIC-400 interrupt controller with 192 interrupt IDs (16 SGI, 16 PPI, 160 SPI).
params:
  base: {type: address, required: true, description: distributor (GICD) base}
  cpu_interface: {type: address, required: true, description: CPU interface (GICC) base}
constants:
  num_interrupts: 192
windows:
  - name: distributor
    base: base
    size: 4KiB
    c_prefix: GICD
    registers:
      - {name: CTLR, offset: 0x000, fields: [{name: ENABLEGRP0, bits: 0}, {name: ENABLEGRP1, bits: 1}]}
      - {name: TYPER, offset: 0x004, access: ro, reset: 0x5, fields: [{name: ITLINESNUMBER, bits: "4:0"}, {name: CPUNUMBER, bits: "7:5"}]}
      - {name: IIDR, offset: 0x008, access: ro, reset: 0x0200143B}
      - {name: IGROUPR, offset: 0x080, count: 6, stride: 4}
      - {name: ISENABLER, offset: 0x100, count: 6, stride: 4, access: w1s}
      - {name: ICENABLER, offset: 0x180, count: 6, stride: 4, access: w1c}
      - {name: ISPENDR, offset: 0x200, count: 6, stride: 4, access: w1s}
      - {name: ICPENDR, offset: 0x280, count: 6, stride: 4, access: w1c}
      - {name: ISACTIVER, offset: 0x300, count: 6, stride: 4, access: w1s}
      - {name: ICACTIVER, offset: 0x380, count: 6, stride: 4, access: w1c}
      - {name: IPRIORITYR, offset: 0x400, count: 48, stride: 4, description: "8-bit priority per ID; byte-accessible"}
      - {name: ITARGETSR, offset: 0x800, count: 48, stride: 4, description: "8-bit CPU target mask per ID; byte-accessible"}
      - {name: ICFGR, offset: 0xC00, count: 12, stride: 4, description: 2 bits per ID (bit 1 = edge)}
      - {name: SGIR, offset: 0xF00, access: wo, fields: [{name: SGIINTID, bits: "3:0"}, {name: CPUTARGETLIST, bits: "23:16"}, {name: TARGETLISTFILTER, bits: "25:24"}]}
  - name: cpu_interface
    base: cpu_interface
    size: 8KiB
    c_prefix: GICC
    registers:
      - {name: CTLR, offset: 0x00, fields: [{name: ENABLEGRP0, bits: 0}, {name: ENABLEGRP1, bits: 1}]}
      - {name: PMR, offset: 0x04, fields: [{name: PRIORITY, bits: "7:0"}]}
      - {name: BPR, offset: 0x08, reset: 0x2, fields: [{name: BINARYPOINT, bits: "2:0"}]}
      - {name: IAR, offset: 0x0C, access: ro, reset: 0x3FF, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: EOIR, offset: 0x10, access: wo, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: RPR, offset: 0x14, access: ro, reset: 0xFF, fields: [{name: PRIORITY, bits: "7:0"}]}
      - {name: HPPIR, offset: 0x18, access: ro, reset: 0x3FF, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: IIDR, offset: 0xFC, access: ro, reset: 0x0202143B}
