# expect: 5:3: input 'in2' of block 's' (sum) is not connected
blocks:
  a:
    type: constant
  s:
    type: sum
    signs: "+-"
  sc:
    type: scope
connections:
  - from: a
    to: s.1
  - from: s
    to: sc
