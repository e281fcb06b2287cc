# An unclosed flow mapping.
# expect: 5:1: error: YAML syntax error: expected ',' or '}', but got '<stream end>'
platform: {name: bad}
cpu: {frequency: 1GHz
