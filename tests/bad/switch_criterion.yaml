# expect: 6:16: block 's' (switch): criterion must be ">=", ">" or "!=0", not '<'
blocks:
  a: {type: sine}
  s:
    type: switch
    criterion: "<"
  sc: {type: scope}
connections:
  - {from: a, to: [s.in1, s.control, s.in3]}
  - {from: s, to: sc}
# schema: invalid
