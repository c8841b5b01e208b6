# expect: 3:11: parameter 'w': 'f' is defined below it; a parameter may only use the ones above it
parameters:
  w: 2*pi*f
  f: 5
blocks:
  u:
    type: sine
    frequency: w
  sc:
    type: scope
connections:
  - from: u
    to: sc
