# expect: 7:28: block 'x' (integrator): x0 has 2 elements; give 1 or 3
simulation:
  stop: 1
blocks:
  u: {type: constant, value: [1, 2, 3]}
  x:
    {type: integrator, x0: [0, 1]}
  sc: {type: scope}
connections:
  - {from: u, to: x}
  - {from: x, to: sc}
