# dx/dt = u - x^3, y = x^3 through a product of three: nonlinear, and
# not a quadratic, so central differences are exact only for a small
# step.  At x(0) = 2: A = -12, B = 1, C = 12, D = 0 (a unit step would
# give (f(3) - f(1))/2 = -13).  For test_analysis_nonlinear.
simulation:
  stop: 1
  output_interval: 0.01
blocks:
  u:  {type: constant, value: 0}
  cube: {type: product, ops: "***"}
  dx: {type: sum, signs: "+-"}
  x:  {type: integrator, x0: 2}
connections:
  - {from: u, to: dx.1}
  - {from: cube, to: dx.2}
  - {from: x, to: [cube.1, cube.2, cube.3]}
  - {from: dx, to: x}
