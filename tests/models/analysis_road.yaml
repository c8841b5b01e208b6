# The suspension's Figure 11 equations written independently of
# models/suspension.yaml, and built differently: the eight signals
# [x', θ', x, θ, y1, y2, y1', y2'] go through one mux into a 2 x 8 gain
# matrix (M^-1 times the equations' coefficients) that gives [x''; θ''].
# Same block names for the sources and integrators as the main model, so
# the analysis tests run on both.  x0 and theta0 set the initial bounce
# and pitch (for modes --decompose); the road then adds to the free
# motion.  Used by test_analysis_*.
parameters:
  m: 2000
  J: 2500
  k1: 30000
  k2: 30000
  c1: 3000
  c2: 3000
  l1: 1
  l2: 1.5
  A: 0.01
  w: 2*pi*(50/3.6)/5
  phi: pi
  x0: 0
  theta0: 0
  # the stiffness and damping matrices' entries
  kxx: k1+k2
  kxt: l2*k2-l1*k1
  ktt: l1^2*k1+l2^2*k2
  cxx: c1+c2
  cxt: l2*c2-l1*c1
  ctt: l1^2*c1+l2^2*c2
simulation:
  stop: 10
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  fig11_y1:    {type: sine, amplitude: A, frequency: w}
  fig11_y2:    {type: sine, amplitude: A, frequency: w, phase: -phi}
  fig11_y1dot: {type: sine, amplitude: A*w, frequency: w, phase: pi/2}
  fig11_y2dot: {type: sine, amplitude: A*w, frequency: w, phase: pi/2 - phi}
  signals: {type: mux, inputs: 8}
  accelerations:
    type: gain
    gain:
      - [-cxx/m, -cxt/m, -kxx/m, -kxt/m, k1/m, k2/m, c1/m, c2/m]
      - [-cxt/J, -ctt/J, -kxt/J, -ktt/J, -k1*l1/J, k2*l2/J, -c1*l1/J, c2*l2/J]
  split: {type: demux}
  fig11_xdot:     {type: integrator, x0: 0}
  fig11_thetadot: {type: integrator, x0: 0}
  fig11_x:        {type: integrator, x0: x0}
  fig11_theta:    {type: integrator, x0: theta0}
  motion: {type: scope, inputs: 2}
connections:
  - {from: fig11_xdot, to: [signals.1, fig11_x]}
  - {from: fig11_thetadot, to: [signals.2, fig11_theta]}
  - {from: fig11_x, to: [signals.3, motion.1]}
  - {from: fig11_theta, to: [signals.4, motion.2]}
  - {from: fig11_y1, to: signals.5}
  - {from: fig11_y2, to: signals.6}
  - {from: fig11_y1dot, to: signals.7}
  - {from: fig11_y2dot, to: signals.8}
  - {from: signals, to: accelerations}
  - {from: accelerations, to: split}
  - {from: split.1, to: fig11_xdot}
  - {from: split.2, to: fig11_thetadot}
