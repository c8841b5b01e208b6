# expect: 8:8: block 'plant' (state_space): B is 3x1 but A is 2x2: B needs 2 rows
blocks:
  u:
    type: step
  plant:
    type: state_space
    A: [[0, 1], [-4, -0.4]]
    B: [[0], [1], [2]]
    C: [[1, 0]]
  sc:
    type: scope
connections:
  - from: u
    to: plant
  - from: plant
    to: sc
