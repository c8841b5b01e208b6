# expect: 7:50: block 'sc' (scope): format must be csv, npy or mat, not 'hdf5'
simulation:
  stop: 1
blocks:
  u:
    type: constant
  sc: {type: scope, file: out.csv, format: [npy, hdf5]}
connections:
  - from: u
    to: sc
# schema: invalid
