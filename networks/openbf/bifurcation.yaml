# Converted by vesselnet.convert.openbf from the openBF model shared/reference-data/openbf-results-bifurcation/bifurcation.yml.
# Inlet tables: bifurcation_inlet.dat (copied beside this file).
name: bifurcation
description: >-
  openBF's regression case test/bifurcation (openBF 1.5, Apache-2.0): an aorta splitting into
  two identical iliacs, each with a three-element windkessel; static-pressure junction.
  openBF's last cycle is in shared/reference-data/openbf-results-bifurcation.

  openBF 1.x model 'bifurcation'
  (shared/reference-data/openbf-results-bifurcation/bifurcation.yml): 3 vessels; nodes: 1
  inflow, 1 static-pressure junction, 2 windkessels. Tube law p = p_ref + beta (sqrt(A) -
  sqrt(A0)) with openBF's beta = (4/3) sqrt(pi) E h0 / A0; h0 from openBF's wall law at
  (Rp+Rd)/2 where not given. Run: 100 cycles of T = 1.1 s; save_at = the last cycle.
units: si
blood: {density: 1060.0, viscosity: 0.004}
initial: {pressure: 0.0, velocity: 0.0}
vessels:
  - name: P
    from: n1
    to: n2
    length: 0.086
    radius: 0.0075824225
    wall: {beta: 6337056.738703517}
    cells: 86
    friction: {profile: 9.0}
  - name: d1
    from: n2
    to: n3
    length: 0.085
    radius: 0.005492
    wall: {beta: 13616109.212379597}
    cells: 85
    friction: {profile: 9.0}
  - name: d2
    from: n2
    to: n4
    length: 0.085
    radius: 0.005492
    wall: {beta: 13616109.212379597}
    cells: 85
    friction: {profile: 9.0}
nodes:
  n1: {type: inflow, flow: {file: bifurcation_inlet.dat, period: 1.1}}
  n2: {type: junction, pressure: static}
  n3: {type: windkessel, R1: 68123000.0, C: 3.6664e-10, R2: 3101300000.0, p_out: 0.0}
  n4: {type: windkessel, R1: 68123000.0, C: 3.6664e-10, R2: 3101300000.0, p_out: 0.0}
solver: {order: 1, cfl: 0.9}
run:
  t_end: 110.0
  save_at: [108.9, 108.911111111, 108.922222222, 108.933333333, 108.944444444, 108.955555556,
            108.966666667, 108.977777778, 108.988888889, 109.0, 109.011111111, 109.022222222,
            109.033333333, 109.044444444, 109.055555556, 109.066666667, 109.077777778,
            109.088888889, 109.1, 109.111111111, 109.122222222, 109.133333333, 109.144444444,
            109.155555556, 109.166666667, 109.177777778, 109.188888889, 109.2, 109.211111111,
            109.222222222, 109.233333333, 109.244444444, 109.255555556, 109.266666667,
            109.277777778, 109.288888889, 109.3, 109.311111111, 109.322222222, 109.333333333,
            109.344444444, 109.355555556, 109.366666667, 109.377777778, 109.388888889, 109.4,
            109.411111111, 109.422222222, 109.433333333, 109.444444444, 109.455555556,
            109.466666667, 109.477777778, 109.488888889, 109.5, 109.511111111, 109.522222222,
            109.533333333, 109.544444444, 109.555555556, 109.566666667, 109.577777778,
            109.588888889, 109.6, 109.611111111, 109.622222222, 109.633333333, 109.644444444,
            109.655555556, 109.666666667, 109.677777778, 109.688888889, 109.7, 109.711111111,
            109.722222222, 109.733333333, 109.744444444, 109.755555556, 109.766666667,
            109.777777778, 109.788888889, 109.8, 109.811111111, 109.822222222, 109.833333333,
            109.844444444, 109.855555556, 109.866666667, 109.877777778, 109.888888889, 109.9,
            109.911111111, 109.922222222, 109.933333333, 109.944444444, 109.955555556,
            109.966666667, 109.977777778, 109.988888889, 110.0]
