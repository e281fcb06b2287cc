# Zynq UltraScale+ APU control registers (UG1087 module "APU", 0xFD5C0000): the
# per-core reset vector base and power-control registers the standalone BSP
# touches at EL3 (boot.S stores RVBARADDRnL/H with one 64-bit store, xil-crt0
# reads PWRCTL to tell a warm restart). Reset values from UG1087. The VP has one
# core and no power management: the values are kept, nothing acts on them.
# ACE_CTRL (0x60), SNOOP_CTRL (0x80) and PWRSTAT (0x94) are not modelled and
# read as 0 like every other offset without a register.
type: zynqmp_apu
kind: peripheral
description: ZynqMP APU control (RVBAR per core, PWRCTL); values are stored, not acted on.
params:
  base: {type: address, required: true, description: register window base (0xFD5C0000 on the ZynqMP)}
windows:
  - name: regs
    base: base
    size: 4KiB
    c_prefix: APU
    reserved: raz_wi
    registers:
      - {name: ERR_CTRL, offset: 0x00, fields: [{name: PSLVERR, bits: 0}]}
      - {name: ISR, offset: 0x10, access: w1c, description: "L2 ECC error interrupt status (never set here)", fields: &apu_irq [{name: INV_APB, bits: 0}]}
      - {name: IMR, offset: 0x14, access: ro, reset: 0x1, fields: *apu_irq}
      - {name: IEN, offset: 0x18, access: wo, fields: *apu_irq}
      - {name: IDS, offset: 0x1C, access: wo, fields: *apu_irq}
      - {name: CONFIG_0, offset: 0x20, reset: 0xF0F, fields: [{name: AA64NAA32, bits: "3:0"}, {name: VINITHI, bits: "11:8"}, {name: CFGTE, bits: "19:16"}, {name: CFGEND, bits: "27:24"}]}
      - {name: CONFIG_1, offset: 0x24, fields: [{name: L2RSTDISABLE, bits: 29}, {name: L1RSTDISABLE, bits: "3:0"}]}
      - {name: RVBARADDR0L, offset: 0x40, reset: 0xFFFF0000, description: "reset vector base of core 0, bits [31:2]", fields: &rvbar_l [{name: ADDR, bits: "31:2"}]}
      - {name: RVBARADDR0H, offset: 0x44, description: "bits [39:32]", fields: &rvbar_h [{name: ADDR, bits: "7:0"}]}
      - {name: RVBARADDR1L, offset: 0x48, reset: 0xFFFF0000, fields: *rvbar_l}
      - {name: RVBARADDR1H, offset: 0x4C, fields: *rvbar_h}
      - {name: RVBARADDR2L, offset: 0x50, reset: 0xFFFF0000, fields: *rvbar_l}
      - {name: RVBARADDR2H, offset: 0x54, fields: *rvbar_h}
      - {name: RVBARADDR3L, offset: 0x58, reset: 0xFFFF0000, fields: *rvbar_l}
      - {name: RVBARADDR3H, offset: 0x5C, fields: *rvbar_h}
      - {name: PWRCTL, offset: 0x90, description: "per-core power-down request (0 after a cold reset)", fields: [{name: CPUPWRDWNREQ, bits: "3:0"}, {name: L2FLUSHREQ, bits: 4}]}
