# An improper transfer function: the error points at num.
# Used by test_blocks_bad_params.
simulation:
  stop: 1
blocks:
  u:
    type: step
  g:
    type: transfer_function
    num: [1, 0, 0, 0]
    den: "s^2 + 2*s + 1"
  sc:
    type: scope
connections:
  - from: u
    to: g
  - from: g
    to: sc
