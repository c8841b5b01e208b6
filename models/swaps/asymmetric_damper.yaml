# Figure 11's dampers with different coefficients in compression and in
# rebound, as real dampers are (most of their force in rebound, so that a
# bump is not passed hard into the body and the wheel is held down after
# it):
#   blocksim run models/suspension.yaml --with models/swaps/asymmetric_damper.yaml
# Each damper gain becomes an fcn of the stretch rate u = y' - x' +- l θ'
# (positive: the wheel's point closes on the body, compression).  The
# condition u > 0 is a switch: the engine locates every reversal of the
# stretch rate as an event and integrates each half-stroke with one
# coefficient, never across the corner.  The mean of the two is the
# paper's c = 3000 N s/m.
swap: "Figure 11's dampers asymmetric: c_comp in compression, c_reb in rebound"
parameters:
  c_comp: 1500                # compression damping (N s/m)
  c_reb: 4500                 # rebound damping (N s/m)
replace:
  fig11_c1: {type: fcn, expression: "u > 0 ? c_comp*u : c_reb*u"}
  fig11_c2: {type: fcn, expression: "u > 0 ? c_comp*u : c_reb*u"}
