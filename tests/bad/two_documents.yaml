# expect: 8:1: a model file holds one YAML document; this is a second one
blocks:
  c: {type: clock}
  sc: {type: scope}
connections:
  - {from: c, to: sc}
---
blocks: {}
# schema: invalid
