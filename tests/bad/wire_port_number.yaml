# expect: 13:11: block 's' (sum) has no output port 2 (it has 1)
blocks:
  a:
    type: constant
  s:
    type: sum
    signs: "++"
  sc:
    type: scope
connections:
  - from: a
    to: [s.1, s.2]
  - from: s.2
    to: sc
