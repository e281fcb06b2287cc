# A reset named by a parameter must name an integer parameter with a literal default.
# expect: 9:5: error: windows[0].registers[0](R).reset: reset 'limt' is not an integer parameter with a literal default (did you mean 'limit'?)
# expect: 10:5: error: windows[0].registers[1](S).reset: reset 'clock' is not an integer parameter with a literal default
type: foo
kind: peripheral
params: {base: {type: address, required: true}, limit: {type: int, default: 7}, clock: {type: frequency, default: 1MHz}}
windows:
  - {name: regs, base: base, size: 4KiB, c_prefix: FOO, registers: [
    {name: R, offset: 0, reset: limt, fields: [{name: X, bits: "7:0"}]},
    {name: S, offset: 4, reset: clock, fields: [{name: X, bits: "7:0"}]}]}
