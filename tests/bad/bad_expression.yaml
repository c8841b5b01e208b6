# expect: 9:19: block 'g', parameter 'gain': unexpected end of expression
parameters:
  k: 3
blocks:
  u:
    type: constant
  g:
    type: gain
    gain: "k*(2 + "
  sc:
    type: scope
connections:
  - from: u
    to: g
  - from: g
    to: sc
