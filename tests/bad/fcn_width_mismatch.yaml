# expect: 6:50: block 'f', parameter 'expression': u2 is 3 wide but u1 is 2 wide: inputs read without an index must be 1 wide or all as wide (index one: u2[1])
blocks:
  a: {type: constant, value: [1, 2]}
  b: {type: constant, value: [1, 2, 3]}
  c: {type: constant, value: 5}
  f: {type: fcn, inputs: 3, expression: "u1*u3 + u2"}
  sc: {type: scope}
connections:
  - {from: a, to: f.1}
  - {from: b, to: f.2}
  - {from: c, to: f.3}
  - {from: f, to: sc}
