# A state-space B with the wrong number of rows: the error points at B.
# Used by test_blocks_bad_params.
simulation:
  stop: 1
blocks:
  u:
    type: constant
  ss:
    type: state_space
    A: [[0, 1], [-4, -0.4]]
    B: [[0], [1], [2]]
    C: [1, 0]
  sc:
    type: scope
connections:
  - from: u
    to: ss
  - from: ss
    to: sc
