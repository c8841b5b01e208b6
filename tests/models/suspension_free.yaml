# Figure 3 of the suspension study alone (free vibration from x0, theta0,
# zero velocities), written as one gain row per equation of motion on
# the mux of [x', theta', x, theta] -- not as models/suspension.yaml
# writes it.  The spectra of x over [0, 20) at 1 kHz: a plain
# periodogram (bins 2 pi/20 s apart) and one zero-padded to 2^22 points,
# as the reference's psd_modeN_paper_ic.x_peak_zero_padded_rad_s were
# computed.  Used by test_suspension_zero_padded.
parameters:
  m: 2000
  J: 2500
  k1: 30000
  k2: 30000
  c1: 3000
  c2: 3000
  l1: 1
  l2: 1.5
  x0: -2.0963
  theta0: 1
simulation:
  stop: 20
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  state: {type: mux, inputs: 4}
  xddot:
    type: gain
    gain: [[-(c1+c2)/m, -(l2*c2-l1*c1)/m, -(k1+k2)/m, -(l2*k2-l1*k1)/m]]
  thetaddot:
    type: gain
    gain: [[-(l2*c2-l1*c1)/J, -(l1^2*c1+l2^2*c2)/J, -(l2*k2-l1*k1)/J, -(l1^2*k1+l2^2*k2)/J]]
  xdot: {type: integrator, x0: 0}
  thetadot: {type: integrator, x0: 0}
  x: {type: integrator, x0: x0}
  theta: {type: integrator, x0: theta0}
  motion: {type: scope, inputs: 2}
  plain: {type: psd, sample_rate: 1000, window: rectangular}
  padded: {type: psd, sample_rate: 1000, window: rectangular, nfft: 2^22}
connections:
  - {from: xdot, to: [state.1, x]}
  - {from: thetadot, to: [state.2, theta]}
  - {from: x, to: [state.3, motion.1, plain, padded]}
  - {from: theta, to: [state.4, motion.2]}
  - {from: state, to: [xddot, thetaddot]}
  - {from: xddot, to: xdot}
  - {from: thetaddot, to: thetadot}
