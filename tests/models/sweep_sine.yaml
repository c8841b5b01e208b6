# b + A sin(2 pi t) into a scope every 0.0025 s over [0, 4], the steady
# window the last quarter [3, 4] (401 samples: a whole period and t = 4).
# Every metric a sweep offers has a closed form here (test_sweep_metrics):
# final b, min b - A, max b + A (the extrema fall on grid points),
# amplitude A, peak max(|b - A|, |b + A|), rms sqrt((400 (b^2 + A^2/2) + b^2)/401).
parameters:
  A: 1.5
  b: 0.25
simulation:
  stop: 4
  output_interval: 0.0025
  steady_fraction: 0.25
blocks:
  src: {type: sine, amplitude: A, frequency: 2*pi, bias: b}
  sc: {type: scope}
connections:
  - {from: src, to: sc}
