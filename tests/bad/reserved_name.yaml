# expect: 4:3: parameters: 's' is reserved (the Laplace variable)
parameters:
  k: 4
  s: 2
blocks:
  c: {type: constant, value: k}
  sc: {type: scope}
connections:
  - {from: c, to: sc}
