# expect: 4:64: block 'table' (lookup_table): values has 2 elements but breakpoints has 3: one value per breakpoint
blocks:
  u: {type: sine}
  table: {type: lookup_table, breakpoints: [-1, 0, 1], values: [0, 1]}
  sc: {type: scope}
connections:
  - {from: u, to: table}
  - {from: table, to: sc}
