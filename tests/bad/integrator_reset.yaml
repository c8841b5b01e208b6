# expect: 6:12: block 'v' (integrator): reset must be none, rising, falling or either, not 'downward'
blocks:
  g: {type: constant, value: -9.81}
  v:
    type: integrator
    reset: downward
  sc: {type: scope}
connections:
  - {from: g, to: v}
  - {from: v, to: sc}
# schema: invalid
