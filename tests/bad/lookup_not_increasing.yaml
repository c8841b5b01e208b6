# expect: 6:18: block 'table' (lookup_table): breakpoints must be strictly increasing: breakpoint 3 (0.5) is not above breakpoint 2 (0.5)
blocks:
  u: {type: sine}
  table:
    type: lookup_table
    breakpoints: [0, 0.5, 0.5, 1]
    values: [0, 1, 2, 3]
  sc: {type: scope}
connections:
  - {from: u, to: table}
  - {from: table, to: sc}
