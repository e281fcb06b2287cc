# The reset value sets bit 8, which no field owns.
# expect: 8:5: error: windows[0].registers[0](R).reset: reset value 0x101 sets bits outside every field (mask 0xff)
type: foo
kind: peripheral
params: {base: {type: address, required: true}}
windows:
  - {name: regs, base: base, size: 4KiB, c_prefix: FOO, registers: [
    {name: R, offset: 0, reset: 0x101, fields: [{name: X, bits: "7:0"}]}]}
