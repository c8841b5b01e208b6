# Figure 8 driven over a 10 mm kerb instead of the sine road: the front
# wheel climbs it at t_kerb, the rear (l1 + l2)/(V/3.6) = 0.18 s later.
#   blocksim run models/suspension.yaml --with models/swaps/kerb.yaml
# Only Figure 8 takes the kerb: Figure 11 is driven by the road's height
# and rate, and a kerb's rate is an impulse.  A speed bump (a smooth
# bump, rate and all) is models/swaps/speed_bump.yaml.
swap: "Figure 8's road sines replaced by steps: a kerb"
parameters:
  h: 0.01                     # kerb height (m)
  t_kerb: 1                   # when the front wheel reaches it (s)
  delay: (l1+l2)/(V/3.6)      # the rear wheel's lag (s)
simulation:
  stop: 10
replace:
  fig8_y1: {type: step, time: t_kerb, final: h}
  fig8_y2: {type: step, time: t_kerb + delay, final: h}
