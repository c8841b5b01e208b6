# An ISO 8608 class C road under a wheel at 50 km/h for 600 s, 8.3 km
# (test_sources_iso8608): the height's PSD in time, G(f) = Gd(f/V)/V,
# estimated by Welch over 58 segments of 20.48 s, against ISO 8608's
# Gd(n) = 256e-6 (n/0.1)^-2 m^3 over the band; its rms against the
# integral of Gd over 0.011 .. 2.83 cycles/m.  No states: the run steps
# from sample to sample.
parameters:
  V: 50/3.6           # m/s
  seed: 1
simulation:
  stop: 600
  output_interval: 0.005
blocks:
  road: {type: road_iso8608, class: C, speed: V, seed: seed}
  sc: {type: scope, inputs: 2}
  spectrum: {type: psd, sample_rate: 200, method: welch, segment: 4096, window: hann}
connections:
  - {from: road.height, to: [sc.1, spectrum]}
  - {from: road.rate, to: sc.2}
