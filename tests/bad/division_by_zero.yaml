# expect: 10:15: block 'g', parameter 'gain': division by zero
parameters:
  m: 0
  k: 30000
blocks:
  u:
    type: constant
  g:
    type: gain
    gain: k / m
  sc:
    type: scope
connections:
  - from: u
    to: g
  - from: g
    to: sc
