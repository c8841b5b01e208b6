# expect: 8:20: block 'g', parameter 'gain': row 2 has 1 elements, row 1 has 2
blocks:
  u:
    type: constant
    value: [1, 2]
  g:
    type: gain
    gain: [[1, 2], [3]]
  sc:
    type: scope
connections:
  - from: u
    to: g
  - from: g
    to: sc
