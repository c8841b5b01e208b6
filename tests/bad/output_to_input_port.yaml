# expect: 8:11: block 'sc' (scope) has no output ports
blocks:
  u:
    type: constant
  sc:
    type: scope
connections:
  - from: sc
    to: u
