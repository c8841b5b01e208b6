# expect: 4:3: simulation: unknown key 'stpo' (did you mean 'stop'?)
simulation:
  start: 0
  stpo: 5
blocks:
  c: {type: constant}
  sc: {type: scope}
connections:
  - {from: c, to: sc}
# schema: invalid
