# expect: 2:8: title: expected a text, not a mapping
title: {a: 1}
blocks:
  g: {type: gain}
# schema: invalid
