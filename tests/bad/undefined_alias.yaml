# expect: 5:11: undefined alias '*missing' (no '&missing' before it)
blocks:
  g:
    type: gain
    gain: *missing
# schema: invalid
