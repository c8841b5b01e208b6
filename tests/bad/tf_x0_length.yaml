# expect: 9:9: block 'g' (transfer_function): x0 has 1 elements but the transfer function has order 2
simulation:
  stop: 1
blocks:
  u: {type: step}
  g:
    type: transfer_function
    num: [1]
    x0: [0]
    den: [1, 2, 1]
  sc: {type: scope}
connections:
  - {from: u, to: g}
  - {from: g, to: sc}
