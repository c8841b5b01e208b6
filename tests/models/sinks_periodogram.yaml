# A sine on an exact bin: 2 sin(2 pi 5 t) + 0.5 sampled at 100 Hz over
# [0, 10) -- N = 1000 samples, 50 whole periods, bins every 0.1 Hz, 5 Hz is
# bin 50.  Used by test_sinks_periodogram.  Rectangular periodogram,
# analytically: P(5 Hz) = A^2 N / (2 fs) = 20, P(0) = b^2 N / fs = 2.5,
# every other bin 0, and sum P df = A^2/2 + b^2 = 2.25 (Parseval).
parameters:
  A: 2
  b: 0.5
  w: 2*pi*5
simulation:
  start: 0
  stop: 10
  rtol: 1e-10
  atol: 1e-12
  output_interval: 0.01
blocks:
  src: {type: sine, amplitude: A, frequency: w, bias: b}
  g: {type: gain, gain: [[1], [3]]}
  p: {type: psd, sample_rate: 100}
  padded: {type: psd, sample_rate: 100, nfft: 4000, file: padded_psd.csv}
  late: {type: psd, sample_rate: 100, start: 5}
  pair: {type: psd, sample_rate: 100}
connections:
  - from: src
    to: [p, padded, late, g]
  - from: g
    to: pair
