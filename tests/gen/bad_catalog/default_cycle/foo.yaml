# Two expression defaults that read each other have no value.
# expect: 8:10: error: params.lanes.default: the expression defaults read each other in a circle: lanes -> units -> lanes
type: foo
kind: hls
c_prefix: FOO
params:
  ndisp: {type: int, default: 64, min: 1, max: 256}
  lanes: {type: int, default: "units // 2", min: 1, max: 256}
  units: {type: int, default: "lanes * 2", min: 1, max: 256}
