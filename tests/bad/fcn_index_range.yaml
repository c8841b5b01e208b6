# expect: 4:47: block 'f', parameter 'expression': u[4]: u is 3 wide
blocks:
  v: {type: constant, value: [1, 2, 3]}
  f: {type: fcn, expression: ["u[1] + u[2]", "u[4]"]}
  sc: {type: scope}
connections:
  - {from: v, to: f}
  - {from: f, to: sc}
