# A Latin-1 byte (0xe9, e-acute) where UTF-8 text is expected.
# expect: 3:29: error: not valid UTF-8 (byte 0xe9); a config is UTF-8 text
platform: {name: bad, d: café}
cpu: {frequency: 1GHz}
