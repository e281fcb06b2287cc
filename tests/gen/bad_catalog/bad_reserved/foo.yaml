# Reserved offsets either fail or read as zero.
# expect: 7:5: error: windows[0].reserved: unknown reserved mode 'ignore' (one of error, raz_wi)
type: foo
kind: peripheral
params: {base: {type: address, required: true}}
windows:
  - {name: regs, base: base, size: 4KiB, c_prefix: FOO, reserved: ignore, registers: [
    {name: R, offset: 0}]}
