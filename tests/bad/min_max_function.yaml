# expect: 7:15: block 'm' (min_max): function must be min or max, not 'mean' (did you mean 'min'?)
blocks:
  a: {type: sine}
  b: {type: constant, value: 0.5}
  m:
    type: min_max
    function: mean
  sc: {type: scope}
connections:
  - {from: a, to: m.1}
  - {from: b, to: m.2}
  - {from: m, to: sc}
# schema: invalid
