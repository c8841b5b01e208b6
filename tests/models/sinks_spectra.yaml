# Spectra of a signal with energy off the bins and at the Nyquist
# frequency, sampled at 100 Hz over [0, 10):
#   x = 0.5 + 2 sin(2 pi 5.33 t) + 0.7 sin(2 pi 37.1 t + 0.3) + sin(2 pi 50 t + pi/2)
# (the last term is (-1)^k at the samples: all of it in the Nyquist bin).
# Every estimate the psd block offers once: test_sinks_spectra computes
# each by direct DFT sums and compares the whole CSV and the results.
parameters:
  fs: 100
simulation:
  stop: 10
  output_interval: 0.01
blocks:
  bias: {type: constant, value: 0.5}
  off_bin: {type: sine, amplitude: 2, frequency: 2*pi*5.33}
  high: {type: sine, amplitude: 0.7, frequency: 2*pi*37.1, phase: 0.3}
  nyquist: {type: sine, amplitude: 1, frequency: 2*pi*50, phase: pi/2}
  x: {type: sum, signs: "++++"}
  per: {type: psd, sample_rate: fs}
  per_odd: {type: psd, sample_rate: fs, nfft: 1001}
  per_hamming: {type: psd, sample_rate: fs, window: hamming, nfft: 2048}
  welch_blackman:
    {type: psd, sample_rate: fs, method: welch, window: blackman, segment: 256, overlap: 0.25,
     nfft: 512, detrend: mean}
  welch_rect:
    {type: psd, sample_rate: fs, method: welch, segment: 128, overlap: 0.5, start: 1, stop: 9}
  welch_hann: {type: psd, sample_rate: fs, method: welch, window: hann, segment: 100, overlap: 0}
connections:
  - {from: bias, to: x.1}
  - {from: off_bin, to: x.2}
  - {from: high, to: x.3}
  - {from: nyquist, to: x.4}
  - {from: x, to: [per, per_odd, per_hamming, welch_blackman, welch_rect, welch_hann]}
