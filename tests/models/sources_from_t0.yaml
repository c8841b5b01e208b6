# Sources that start at the run's first instant or well after it
# (test_sources_from_t0): a ramp and a chirp whose start is t0 = 0 (no
# event turns them on: init must), a pulse train whose delay is three
# periods away (its first edge is pulse 0's rise, found from k < 0), and
# a CSV series whose first sample is at 0.5 s (before it, its first
# value).  Closed forms:
#   r = 1 + 2 t
#   c = sin(2 pi P(t)), P = t + t^2 (f 1 -> 3 Hz over 1 s), 2 + 3 (t - 1) after
#   p = 1 on [1 + 0.3 k, 1.15 + 0.3 k), 0 before 1 s
#   f = 2 before 0.5 s, linear 2 -> 4 -> 1 at 0.5, 1, 1.5 s, 1 after
simulation:
  stop: 2
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  r:  {type: ramp, slope: 2, start: 0, initial: 1}
  c:  {type: chirp, f0: 1, f1: 3, duration: 1, start: 0}
  p:  {type: pulse, period: 0.3, width: 0.5, delay: 1}
  f:  {type: from_csv, file: sources_late.csv, column: v}
  sc: {type: scope, inputs: 4}
connections:
  - {from: r, to: sc.1}
  - {from: c, to: sc.2}
  - {from: p, to: sc.3}
  - {from: f, to: sc.4}
