# Welch estimates of 2 sin(2 pi 5 t) + b at 100 Hz over [0, 10): segments
# of 200 samples (2 s, 10 periods; bins every 0.5 Hz, 5 Hz is bin 10),
# half overlapping: 9 segments.  Used by test_sinks_welch.  For a periodic
# Hann, Hamming or Blackman window, w^2 only has DFT bins 0..4, so the
# window cannot mix the sine's bins with DC: sum P df is exactly
# b^2 + A^2/2, and A^2/2 with each segment's mean removed.
parameters:
  A: 2
  w: 2*pi*5
simulation:
  start: 0
  stop: 10
  rtol: 1e-10
  atol: 1e-12
  output_interval: 0.01
blocks:
  small: {type: sine, amplitude: A, frequency: w, bias: 0.5}
  large: {type: sine, amplitude: A, frequency: w, bias: 3}
  hann:
    type: psd
    method: welch
    window: hann
    segment: 200
    overlap: 0.5
  hamming: {type: psd, method: welch, window: hamming, segment: 200}
  blackman: {type: psd, method: welch, window: blackman, segment: 200, nfft: 800}
  detrended: {type: psd, method: welch, window: hann, segment: 200, detrend: mean}
connections:
  - from: small
    to: [hann, hamming, blackman]
  - from: large
    to: detrended
