# expect: 9:20: block 'f', parameter 'expression': 'u3': the block has 2 inputs, u1 .. u2 (inputs: 3 gives it a u3)
blocks:
  a: {type: sine}
  b: {type: constant, value: 1}
  f:
    type: fcn
    inputs: 2
    expression:
      - "u1 + u2 + u3"
      - "u1 - u2"
  sc: {type: scope}
connections:
  - {from: a, to: f.1}
  - {from: b, to: f.2}
  - {from: f, to: sc}
