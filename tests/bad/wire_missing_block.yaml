# expect: 9:9: connections: no block named 'scpe' (did you mean 'scope'?)
blocks:
  u:
    type: constant
  scope:
    type: scope
connections:
  - from: u
    to: scpe
