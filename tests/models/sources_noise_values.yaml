# white_noise's values themselves (test_sources_noise_values): hit k of
# seed 12345 is mean + sqrt(psd / T) N_k, N_k Box-Muller's cosine branch
# on uniforms 2 (2k) and 2 (2k) + 1 of random.c's splitmix64 stream (hit
# k >= 0 is number 2k), which the test computes with a splitmix64 of its
# own.  Recorded at T/2: each value seen twice.
simulation:
  stop: 10
  output_interval: 0.05
blocks:
  n:  {type: white_noise, psd: 0.5, sample_time: 0.1, seed: 12345, mean: 0.25}
  sc: {type: scope}
connections:
  - {from: n, to: sc}
