# The default 2 is not odd although the parameter must be.
# expect: 7:11: error: params.window.default: '2' must be odd
type: foo
kind: hls
c_prefix: FOO
params:
  window: {type: int, default: 2, min: 1, max: 9, odd: true}
