# The mass-spring as a state-space block, x = (position, velocity),
# x0 = [1, 0], input held at zero: the free response.  B is written flat
# (a column, by the block's convenience rule).  Used by
# test_blocks_mass_spring_ss.
parameters:
  m: 1
  c: 0.4
  k: 4
simulation:
  start: 0
  stop: 10
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  zero:
    type: constant
    value: 0
  ss:
    type: state_space
    A: [[0, 1], ["-k/m", "-c/m"]]
    B: [0, "1/m"]
    C: [[1, 0], [0, 1]]
    x0: [1, 0]
  sc:
    type: scope
connections:
  - from: zero
    to: ss
  - from: ss
    to: sc
