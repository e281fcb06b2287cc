# 'rx' is not an access mode.
# expect: 8:35: error: windows[0].registers[0](R).fields[0].access: unknown access 'rx' (one of rw, ro, wo, w1c, w1s, tow, rc)
type: foo
kind: peripheral
params: {base: {type: address, required: true}}
windows:
  - {name: regs, base: base, size: 4KiB, c_prefix: FOO, registers: [
    {name: R, offset: 0, fields: [{name: X, bits: 0, access: rx}]}]}
