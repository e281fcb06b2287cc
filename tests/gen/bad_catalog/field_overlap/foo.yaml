# Fields X (3:0) and Y (4:2) share bits 3:2.
# expect: 8:59: error: windows[0].registers[0](R).fields[1]: field 'Y' bits 4:2 overlap field 'X' bits 3:0
type: foo
kind: peripheral
params: {base: {type: address, required: true}}
windows:
  - {name: regs, base: base, size: 4KiB, c_prefix: FOO, registers: [
    {name: R, offset: 0, fields: [{name: X, bits: "3:0"}, {name: Y, bits: "4:2"}]}]}
