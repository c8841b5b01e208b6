# expect: 13:9: input 'in' of block 'sc' is driven twice (already by 'a', line 11)
blocks:
  a:
    type: constant
  b:
    type: constant
  sc:
    type: scope
connections:
  - from: a
    to: sc
  - from: b
    to: sc
