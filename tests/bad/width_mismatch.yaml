# expect: 8:11: block 'g' (gain): gain is 2x2 but its input is 3 wide
blocks:
  a:
    type: constant
    value: [1, 2, 3]
  g:
    type: gain
    gain: [[1, 0], [0, 1]]
  sc:
    type: scope
connections:
  - from: a
    to: g
  - from: g
    to: sc
