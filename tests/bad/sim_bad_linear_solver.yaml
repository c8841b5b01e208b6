# expect: 4:18: simulation: linear_solver must be auto, dense, band, klu or gmres
simulation:
  stop: 10
  linear_solver: sparse
blocks:
  u:
    type: constant
  sc:
    type: scope
connections:
  - from: u
    to: sc
# schema: invalid
