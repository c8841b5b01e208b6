# A sum sign that is not '+', '-' or '|': the error points at signs.
# Used by test_blocks_bad_params.
simulation:
  stop: 1
blocks:
  a:
    type: constant
  b:
    type: constant
  total:
    type: sum
    signs: "+*"
  sc:
    type: scope
connections:
  - from: a
    to: total.1
  - from: b
    to: total.2
  - from: total
    to: sc
