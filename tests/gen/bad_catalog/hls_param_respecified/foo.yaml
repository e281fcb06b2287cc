# An entry may give an inherited parameter its own default, not a new spec.
# expect: 7:3: error: params.ii: parameter 'ii' defined twice
type: foo
kind: hls
c_prefix: FOO
params:
  ii: {type: int, default: 2, min: 2}
