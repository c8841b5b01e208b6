# expect: 7:10: block 'tf' (transfer_function): improper transfer function: numerator degree 2 exceeds denominator degree 1
blocks:
  u:
    type: step
  tf:
    type: transfer_function
    num: "s^2 + 1"
    den: "s + 1"
  sc:
    type: scope
connections:
  - from: u
    to: tf
  - from: tf
    to: sc
