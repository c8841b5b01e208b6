# dx/dt = u - x^2, y = x^2 through a product block: nonlinear.  At
# x(0) = 2: A = -4, B = 1, C = 4, D = 0.  For test_analysis_nonlinear.
simulation:
  stop: 1
  output_interval: 0.01
blocks:
  u:  {type: constant, value: 0}
  w:  {type: sine, amplitude: 1, frequency: 2}
  sq: {type: product, ops: "**"}
  dx: {type: sum, signs: "+-+"}
  x:  {type: integrator, x0: 2}
connections:
  - {from: u, to: dx.1}
  - {from: sq, to: dx.2}
  - {from: w, to: dx.3}
  - {from: x, to: [sq.1, sq.2]}
  - {from: dx, to: x}
