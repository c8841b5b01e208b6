# expect: 8:24: block 'tyre', parameter 'expression': unknown name 'kk' (did you mean 'kt'?)
parameters:
  kt: 2e5
blocks:
  s: {type: sine}
  tyre:
    type: fcn
    expression: max(0, kk*u)
  sc: {type: scope}
connections:
  - {from: s, to: tyre}
  - {from: tyre, to: sc}
