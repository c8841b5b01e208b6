# expect: 7:12: block 's' (sum): signs: '*' is not '+', '-' or '|'
blocks:
  u:
    type: constant
  s:
    type: sum
    signs: "+*"
  sc:
    type: scope
connections:
  - from: u
    to: [s.1, s.2]
  - from: s
    to: sc
