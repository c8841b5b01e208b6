# expect: 2:1: expected a mapping with 'blocks' and 'connections'
- just
- a list
