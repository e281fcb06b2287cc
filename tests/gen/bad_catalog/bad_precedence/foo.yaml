# 'first' is not a precedence.
# expect: 8:35: error: windows[0].registers[0](R).fields[0].precedence: precedence must be hw (hardware wins a same-cycle access) or sw, got 'first'
type: foo
kind: peripheral
params: {base: {type: address, required: true}}
windows:
  - {name: regs, base: base, size: 4KiB, c_prefix: FOO, registers: [
    {name: R, offset: 0, fields: [{name: X, bits: 0, precedence: first}]}]}
