# The suspension study of models/suspension.yaml built from the car
# written once (models/lib/): Figure 3 is the car on a flat road started
# from its initial condition, Figure 11 the same car on the sine road.
# Every block of both figures comes from three small files --
#   lib/car.yaml                 the car: a body on two corners
#   lib/bounce_pitch_body.yaml   m x'' = F1 + F2, J θ'' = -l1 F1 + l2 F2
#   lib/suspension_corner.yaml   F = k (y - x + arm θ) + c (y' - x' + arm θ')
#   lib/sine_road.yaml           y1, y2 and their rates
# -- and it gives the numbers of models/suspension.yaml (tests/
# test_subsystems.c checks it).  models/suspension.yaml itself stays as
# the paper draws it, block for block.
#
#   blocksim run models/suspension_lib.yaml
#   blocksim run models/suspension_lib.yaml -p c1=1000 -p c2=1000
#   blocksim graph models/suspension_lib.yaml -o car.svg
#
# The parameters are those of models/suspension.yaml; each car is passed
# them, so -p c1=... changes both cars, and -p fig11_car/c1=... only one.
title: "2-DOF car suspension, Figures 3 and 11, from the car in models/lib"
parameters:
  m: 2000             # body mass (kg)
  J: 2500             # pitch inertia about the centre of mass (kg m^2)
  k1: 30000           # front stiffness, tyre and suspension (N/m)
  k2: 30000           # rear stiffness (N/m)
  c1: 3000            # front damping (N s/m)
  c2: 3000            # rear damping (N s/m)
  l1: 1               # centre of mass to front axle (m)
  l2: 1.5             # centre of mass to rear axle (m)
  V: 50               # speed (km/h)
  A: 0.01             # road amplitude (m)
  lambda: 5           # road wavelength (m)
  x0: -2.0963         # Figure 3: initial bounce (m); default mode 1's shape
  theta0: 1           # Figure 3: initial pitch (rad)
  w: 2*pi*(V/3.6)/lambda      # road frequency seen by a wheel (rad/s)
  phi: 2*pi*(l1+l2)/lambda    # rear wheel's phase lag (rad)
  T_end: 60           # stop time (s)
  T_psd: 20           # the spectra use the record [0, T_psd) (s)
simulation:
  stop: T_end
  output_interval: 0.0005
  rtol: 1e-10
  atol: 1e-12
  steady_fraction: 0.25
blocks:
  # ---- Figure 3: free vibration, the car on a flat road -------------------
  fig3_flat: {type: constant, value: 0}
  fig3_car:
    type: subsystem
    file: lib/car.yaml
    parameters: {m: m, J: J, k1: k1, k2: k2, c1: c1, c2: c2, l1: l1, l2: l2,
                 x0: x0, theta0: theta0}
  fig3_bounce:     {type: scope, unit: m, labels: [fig3_x]}
  fig3_pitch:      {type: scope, unit: rad, labels: [fig3_theta]}
  fig3_bounce_psd: {type: psd, sample_rate: 1000, window: rectangular, stop: T_psd, unit: m}
  fig3_pitch_psd:  {type: psd, sample_rate: 1000, window: rectangular, stop: T_psd, unit: rad}

  # ---- Figure 11: the same car driven by the road -------------------------
  fig11_road:
    type: subsystem
    file: lib/sine_road.yaml
    parameters: {A: A, w: w, phi: phi}
  fig11_car:
    type: subsystem
    file: lib/car.yaml
    parameters: {m: m, J: J, k1: k1, k2: k2, c1: c1, c2: c2, l1: l1, l2: l2}
  fig11_bounce: {type: scope, scale: 1000, unit: mm, labels: [fig11_x]}
  fig11_pitch:  {type: scope, scale: 1000, unit: mrad, labels: [fig11_theta]}
connections:
  - {from: fig3_flat, to: [fig3_car.1, fig3_car.2, fig3_car.3, fig3_car.4]}
  - {from: fig3_car.x, to: [fig3_bounce, fig3_bounce_psd]}
  - {from: fig3_car.theta, to: [fig3_pitch, fig3_pitch_psd]}
  - {from: fig11_road.front, to: fig11_car.front_road}
  - {from: fig11_road.front_rate, to: fig11_car.front_road_rate}
  - {from: fig11_road.rear, to: fig11_car.rear_road}
  - {from: fig11_road.rear_rate, to: fig11_car.rear_road_rate}
  - {from: fig11_car.x, to: fig11_bounce}
  - {from: fig11_car.theta, to: fig11_pitch}
