# expect: 3:53: block 'p' (pulse): give width (a fraction of the period) or duration (seconds), not both
blocks:
  p: {type: pulse, period: 1, width: 0.2, duration: 0.3}
  sc: {type: scope}
connections:
  - {from: p, to: sc}
