# expect: 4:83: block 'table' (lookup_table): extrapolation must be clip or linear, not 'linaer' (did you mean 'linear'?)
blocks:
  u: {type: sine}
  table: {type: lookup_table, breakpoints: [0, 1], values: [0, 2], extrapolation: linaer}
  sc: {type: scope}
connections:
  - {from: u, to: table}
  - {from: table, to: sc}
# schema: invalid
