# Arm GIC-400 (CoreLink, GICv2): distributor and CPU interface windows.
# Offsets, names and semantics from the GICv2 architecture specification (IHI 0048B, ch. 4)
# and the GIC-400 TRM (DDI 0471B, ch. 3), as UG1087 (ACPU_GIC) lists them for the ZynqMP.
# One CPU interface; every access is Secure (the VP's bus carries no NS attribute and the
# firmware runs at EL3 or Secure EL1), so the registers show their Secure view.
# Reserved offsets and the registers of unimplemented interrupts are RAZ/WI (IHI 0048B 4.1.2).
type: gic400
kind: peripheral
description: GIC-400 interrupt controller with 192 interrupt IDs (16 SGIs, PPIs 25..31, 160 SPIs).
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
    reserved: raz_wi
    registers:
      - {name: CTLR, offset: 0x000, description: "Secure view: forwarding of Group 0 and Group 1",
         fields: [{name: ENABLEGRP0, bits: 0}, {name: ENABLEGRP1, bits: 1}]}
      - {name: TYPER, offset: 0x004, access: ro, reset: 0xFC05,
         description: "32 x (ITLinesNumber + 1) = 192 IDs, one CPU interface, Security Extensions, 31 LSPIs",
         fields: [{name: ITLINESNUMBER, bits: "4:0"}, {name: CPUNUMBER, bits: "7:5"},
                  {name: SECURITYEXTN, bits: 10}, {name: LSPI, bits: "15:11"}]}
      - {name: IIDR, offset: 0x008, access: ro, reset: 0x0200143B, description: "GIC-400 r0p1, implementer Arm (0x43B)",
         fields: [{name: IMPLEMENTER, bits: "11:0"}, {name: REVISION, bits: "15:12"},
                  {name: VARIANT, bits: "19:16"}, {name: PRODUCTID, bits: "31:24"}]}
      - {name: IGROUPR, offset: 0x080, count: 6, stride: 4, description: "1 bit per ID: 0 = Group 0, 1 = Group 1"}
      - {name: ISENABLER, offset: 0x100, count: 6, stride: 4, access: w1s,
         description: "SGI bits are RAO/WI on the GIC-400 (always enabled)"}
      - {name: ICENABLER, offset: 0x180, count: 6, stride: 4, access: w1c}
      - {name: ISPENDR, offset: 0x200, count: 6, stride: 4, access: w1s,
         description: "reads include asserted level inputs; SGI bits are read-only (use SPENDSGIR)"}
      - {name: ICPENDR, offset: 0x280, count: 6, stride: 4, access: w1c}
      - {name: ISACTIVER, offset: 0x300, count: 6, stride: 4, access: w1s}
      - {name: ICACTIVER, offset: 0x380, count: 6, stride: 4, access: w1c}
      - {name: IPRIORITYR, offset: 0x400, count: 48, stride: 4,
         description: "8-bit priority per ID, byte-accessible; bits [7:3] implemented (32 levels)"}
      - {name: ITARGETSR, offset: 0x800, count: 48, stride: 4,
         description: "8-bit CPU target mask per ID, byte-accessible; IDs 0..31 read-only, reading the own CPU (0x01)"}
      - {name: ICFGR, offset: 0xC00, count: 12, stride: 4, reset: 0x55555555,
         description: "2 bits per ID, bit 1 = edge-triggered; ICFGR0 (SGIs) reads 0xAAAAAAAA, ICFGR1 (PPIs 25..31, level) 0x55540000, both read-only; SPI bit 0 (1-N model) is read-only"}
      - {name: PPISR, offset: 0xD00, access: ro, description: "input levels of PPIs 25..31 at bits [15:9]"}
      - {name: SPISR, offset: 0xD04, count: 5, stride: 4, access: ro, description: "input levels of SPIs 32..191"}
      - {name: SGIR, offset: 0xF00, access: wo,
         fields: [{name: SGIINTID, bits: "3:0"}, {name: NSATT, bits: 15}, {name: CPUTARGETLIST, bits: "23:16"},
                  {name: TARGETLISTFILTER, bits: "25:24"}]}
      - {name: CPENDSGIR, offset: 0xF10, count: 4, stride: 4, access: w1c,
         description: "one byte per SGI, one bit per source CPU; byte-accessible"}
      - {name: SPENDSGIR, offset: 0xF20, count: 4, stride: 4, access: w1s,
         description: "one byte per SGI, one bit per source CPU; byte-accessible"}
      - {name: PIDR4, offset: 0xFD0, access: ro, reset: 0x04}
      - {name: PIDR5, offset: 0xFD4, access: ro}
      - {name: PIDR6, offset: 0xFD8, access: ro}
      - {name: PIDR7, offset: 0xFDC, access: ro}
      - {name: PIDR0, offset: 0xFE0, access: ro, reset: 0x90}
      - {name: PIDR1, offset: 0xFE4, access: ro, reset: 0xB4}
      - {name: PIDR2, offset: 0xFE8, access: ro, reset: 0x2B}
      - {name: PIDR3, offset: 0xFEC, access: ro}
      - {name: CIDR0, offset: 0xFF0, access: ro, reset: 0x0D}
      - {name: CIDR1, offset: 0xFF4, access: ro, reset: 0xF0}
      - {name: CIDR2, offset: 0xFF8, access: ro, reset: 0x05}
      - {name: CIDR3, offset: 0xFFC, access: ro, reset: 0xB1}
  - name: cpu_interface
    base: cpu_interface
    size: 8KiB
    c_prefix: GICC
    reserved: raz_wi
    registers:
      - {name: CTLR, offset: 0x00, description: "Secure view",
         fields: [{name: ENABLEGRP0, bits: 0}, {name: ENABLEGRP1, bits: 1}, {name: ACKCTL, bits: 2},
                  {name: FIQEN, bits: 3}, {name: CBPR, bits: 4}, {name: FIQBYPDISGRP0, bits: 5},
                  {name: IRQBYPDISGRP0, bits: 6}, {name: FIQBYPDISGRP1, bits: 7}, {name: IRQBYPDISGRP1, bits: 8},
                  {name: EOIMODES, bits: 9}, {name: EOIMODENS, bits: 10}]}
      - {name: PMR, offset: 0x04, description: "priority mask; bits [7:3] implemented",
         fields: [{name: PRIORITY, bits: "7:0"}]}
      - {name: BPR, offset: 0x08, reset: 0x2, description: "binary point; 2 is the minimum with 5 priority bits",
         fields: [{name: BINARYPOINT, bits: "2:0"}]}
      - {name: IAR, offset: 0x0C, access: ro, reset: 0x3FF, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: EOIR, offset: 0x10, access: wo, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: RPR, offset: 0x14, access: ro, reset: 0xFF, fields: [{name: PRIORITY, bits: "7:0"}]}
      - {name: HPPIR, offset: 0x18, access: ro, reset: 0x3FF, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: ABPR, offset: 0x1C, reset: 0x3, description: "Group 1 binary point (with CBPR = 0); minimum 3",
         fields: [{name: BINARYPOINT, bits: "2:0"}]}
      - {name: AIAR, offset: 0x20, access: ro, reset: 0x3FF, description: "acknowledges Group 1 only",
         fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: AEOIR, offset: 0x24, access: wo, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: AHPPIR, offset: 0x28, access: ro, reset: 0x3FF, fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
      - {name: APR0, offset: 0xD0, access: ro, description: "active Group 0 preemption levels, bit = priority >> 3"}
      - {name: NSAPR0, offset: 0xE0, access: ro, description: "active Group 1 preemption levels, bit = priority >> 3"}
      - {name: IIDR, offset: 0xFC, access: ro, reset: 0x0202143B,
         fields: [{name: IMPLEMENTER, bits: "11:0"}, {name: REVISION, bits: "15:12"},
                  {name: ARCHITECTURE, bits: "19:16"}, {name: PRODUCTID, bits: "31:20"}]}
      - {name: DIR, offset: 0x1000, access: wo, description: "deactivates an ID when EOImodeS = 1",
         fields: [{name: INTID, bits: "9:0"}, {name: CPUID, bits: "12:10"}]}
