# expect: 5:11: block 'plant': unknown block type 'tf' (did you mean 'transfer_function'?)
blocks:
  u: {type: step}
  plant:
    type: tf
    num: [1]
    den: [1, 1]
connections:
  - {from: u, to: plant}
# schema: invalid
