# expect: 3:8: parameter 'c1': unknown key 'valeu' (did you mean 'value'?) (a parameter is a value, or {value, min, max, unit, doc})
parameters:
  c1: {valeu: 3000, min: 500}
blocks:
  g: {type: gain, gain: c1}
# schema: invalid
