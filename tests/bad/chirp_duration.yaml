# expect: 3:44: block 'c' (chirp): duration must be a positive number of seconds, not 0
blocks:
  c: {type: chirp, f0: 1, f1: 5, duration: 0}
  sc: {type: scope}
connections:
  - {from: c, to: sc}
