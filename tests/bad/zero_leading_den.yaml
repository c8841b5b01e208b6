# expect: 8:10: block 'tf' (transfer_function): the leading denominator coefficient is zero (write den without leading zeros)
blocks:
  u:
    type: step
  tf:
    type: transfer_function
    num: [1]
    den: [0, 1, 2]
  sc:
    type: scope
connections:
  - from: u
    to: tf
  - from: tf
    to: sc
