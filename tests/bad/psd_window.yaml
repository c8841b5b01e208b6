# expect: 9:13: block 'p' (psd): window must be rectangular, hann, hamming or blackman, not 'han' (did you mean 'hann'?)
simulation: {stop: 1}
blocks:
  s: {type: sine}
  p:
    type: psd
    sample_rate: 100
    method: welch
    window: han
connections:
  - {from: s, to: p}
# schema: invalid
