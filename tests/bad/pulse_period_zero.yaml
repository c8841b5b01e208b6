# expect: 3:28: block 'p' (pulse): period must be a positive number of seconds, not 0
blocks:
  p: {type: pulse, period: 2*0, width: 0.5}
  sc: {type: scope}
connections:
  - {from: p, to: sc}
