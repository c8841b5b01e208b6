# expect: 3:47: block 'n' (white_noise): sample_time must be a positive number of seconds, not -0.01
blocks:
  n: {type: white_noise, psd: 1, sample_time: -0.01}
  sc: {type: scope}
connections:
  - {from: n, to: sc}
