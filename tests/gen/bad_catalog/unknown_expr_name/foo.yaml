# The stream width refers to a parameter that does not exist.
# expect: 7:5: error: streams[0].width: expression 'bitz' uses unknown parameter 'bitz'
type: foo
kind: hls
c_prefix: FOO
streams:
  - {name: m_axis, dir: out, width: bitz}
