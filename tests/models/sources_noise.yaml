# Band-limited white noise (test_sources_white_noise): psd 0.02 held for
# 0.01 s, so variance psd / T = 2; 10^5 values recorded by a scope on a
# grid twice as fine (each value seen twice: held), and their spectrum
# by a psd block sampling at exactly 1/T (one-sided density 2 psd = 0.04).
parameters:
  T: 0.01
  seed: 8
simulation:
  stop: 1000
  output_interval: T/2
blocks:
  n: {type: white_noise, psd: 0.02, sample_time: T, seed: seed}
  sc: {type: scope}
  spectrum: {type: psd, sample_rate: 1/T, method: welch, segment: 1000, window: hann}
connections:
  - {from: n, to: [sc, spectrum]}
