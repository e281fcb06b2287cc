# Zynq UltraScale+ system timestamp counter control (UG1087 module "IOU_SCNTRS",
# 0xFF260000), which starts the Arm generic counter the cores' CNTPCT reads.
# The VP starts as the board does after the FSBL: the counter runs (CNTCR.EN = 1)
# at cpu.timer_frequency. Writes are stored; the counter itself is the generic
# timer's and is not stopped or reloaded from here. The counter value registers
# are not modelled and read as 0 like every other offset without a register.
type: zynqmp_iou_scntrs
kind: peripheral
description: ZynqMP system counter control (CNTCR, base frequency); the counter runs from reset.
params:
  base: {type: address, required: true, description: register window base (0xFF260000 on the ZynqMP)}
windows:
  - name: regs
    base: base
    size: 4KiB
    c_prefix: SCNTRS
    reserved: raz_wi
    registers:
      - {name: CNTCR, offset: 0x00, reset: 0x1, description: "counter control; enabled, as the FSBL leaves it", fields: [{name: EN, bits: 0}, {name: HDBG, bits: 1}]}
      - {name: CNTSR, offset: 0x04, access: ro, fields: [{name: DBGH, bits: 1}]}
      - {name: BASE_FREQUENCY_ID, offset: 0x20, description: "counter frequency in Hz, for software to read back"}
