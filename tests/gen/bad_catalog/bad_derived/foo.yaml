# A derived constant needs an UPPER_CASE name, may not shadow a parameter's macro and uses known parameters.
# expect: 9:5: error: derived[0].name: derived names are UPPER_CASE identifiers, got 'mask'
# expect: 10:5: error: derived[1].name: 'WIDTH' would repeat the macro of parameter 'width'
# expect: 11:5: error: derived[2].expr: expression '(1 << depth) - 1' uses unknown parameter 'depth'
type: foo
kind: peripheral
params: {base: {type: address, required: true}, width: {type: int, default: 8}}
derived:
  - {name: mask, expr: "(1 << width) - 1"}
  - {name: WIDTH, expr: "width"}
  - {name: MASK, expr: "(1 << depth) - 1"}
