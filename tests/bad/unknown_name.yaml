# expect: 10:11: block 'g', parameter 'gain': unknown name 'k3' (did you mean 'k1'?)
parameters:
  k1: 30000
  m: 2000
blocks:
  u:
    type: constant
  g:
    type: gain
    gain: k3/m
  sc:
    type: scope
connections:
  - from: u
    to: g
  - from: g
    to: sc
