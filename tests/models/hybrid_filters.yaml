# Continuous controllers and filters (test_hybrid_filters):
#   slope   derivative of sin t through s/(0.1 s + 1), from rest
#   settling the same from a filter state x0 = 0.5: 0.5 e^(-10 t) more in x
#   ctl     pid P 0.5, I 1, D 2, N 5 on e = 1: 0.5 + t + 10 e^(-5 t)
#   held    pid P 0.5, I 1 with limits [-2, 2] on e = 1 until t = 3, -1
#           after: 0.5 + t until the limit at 1.5; the integral clamped
#           there (anti-windup), so at t = 3 the output drops to
#           -0.5 + 1.5 = 1 and falls as 4 - t to the lower limit at 6
#   sampled pid P 0, I 2, D 1, N 5, x0 0.25 on e = sin t (it feeds e
#           through for its D term alone): 2 (1.25 - cos t) + 5 (sin t - f),
#           f = 5/26 (5 sin t - cos t + e^(-5 t)) the filtered e; listed
#           first, so that only its feedthrough puts it after the sine
simulation:
  stop: 8
  rtol: 1e-10
  atol: 1e-12
  output_interval: 0.01
blocks:
  sampled:
    type: pid
    P: 0
    I: 2
    D: 1
    N: 5
    x0: 0.25
  s:
    type: sine
    frequency: 1
  slope:
    type: derivative
    time_constant: 0.1
  settling:
    type: derivative
    time_constant: 0.1
    x0: 0.5
  one:
    type: constant
    value: 1
  ctl:
    type: pid
    P: 0.5
    I: 1
    D: 2
    N: 5
  e:
    type: step
    time: 3
    initial: 1
    final: -1
  held:
    type: pid
    P: 0.5
    I: 1
    limits: [-2, 2]
  sc:
    type: scope
    inputs: 5
connections:
  - from: s
    to: [slope, sampled, settling]
  - from: one
    to: ctl
  - from: e
    to: held
  - from: slope
    to: sc.1
  - from: ctl
    to: sc.2
  - from: held
    to: sc.3
  - from: sampled
    to: sc.4
  - from: settling
    to: sc.5
