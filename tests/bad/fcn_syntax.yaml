# expect: 6:38: block 'f', parameter 'expression': unexpected ')'
parameters:
  k: 2
blocks:
  s: {type: sine}
  f: {type: fcn, expression: "k*(u + )"}
  sc: {type: scope}
connections:
  - {from: s, to: f}
  - {from: f, to: sc}
