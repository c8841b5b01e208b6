# expect: 4:11: a text with a NUL byte (\0) in it
blocks:
  g:
    type: "gain\0junk"
# schema: invalid
