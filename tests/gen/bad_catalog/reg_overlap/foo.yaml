# B at 0x04 overlaps the 2-element array A (0x00, 0x04).
# expect: 9:5: error: windows[0].registers[1]: register 'B' at 0x4 overlaps register 'A' at 0x0
type: foo
kind: peripheral
params: {base: {type: address, required: true}}
windows:
  - {name: regs, base: base, size: 4KiB, c_prefix: FOO, registers: [
    {name: A, offset: 0x00, count: 2, stride: 4},
    {name: B, offset: 0x04}]}
