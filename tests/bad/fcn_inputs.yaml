# expect: 3:26: block 'f' (fcn): inputs must be a whole number from 0 to 1024, not 1.5
blocks:
  f: {type: fcn, inputs: 1.5, expression: "t"}
  sc: {type: scope}
connections:
  - {from: f, to: sc}
