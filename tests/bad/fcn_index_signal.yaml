# expect: 5:45: block 'f', parameter 'expression': an index must be a constant (a number or an expression of parameters)
blocks:
  v: {type: constant, value: [1, 2, 3]}
  s: {type: sine}
  f: {type: fcn, inputs: 2, expression: "u1[u2]"}
  sc: {type: scope}
connections:
  - {from: v, to: f.1}
  - {from: s, to: f.2}
  - {from: f, to: sc}
