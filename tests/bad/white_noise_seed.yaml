# expect: 3:42: block 'n' (white_noise): seed must be a whole number from 0 to 2^53, not 2.5
blocks:
  n: {type: white_noise, psd: 0.1, seed: 2.5}
  sc: {type: scope}
connections:
  - {from: n, to: sc}
