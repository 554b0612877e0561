name: suction-w5000
description: >
  Paper Fig. 4, solid lines: the insertion set-up with a catheter of radius
  0.1 cm and constant suction, catheter velocity w = -5000 cm/s (blood leaves through the
  catheter towards the inlet).  Expect a constriction of the vessel and a strong pressure
  drop at the tip; the flow in the free segment is reduced but stays positive.  Gross flow A u + A_c w shows the volume the catheter removes.
units: cgs
blood: {density: 1.0}
vessels:
  - name: proximal
    from: inlet
    to: tip
    length: 5.0
    radius: 0.5
    wall: {young_modulus: 3.0e+6, thickness: 0.05}
    cells: 400
    catheter: {radius: 0.1, velocity: -5000.0}
  - name: distal
    from: tip
    to: outlet
    length: 5.0
    radius: 0.5
    wall: {young_modulus: 3.0e+6, thickness: 0.05}
    cells: 400
nodes:
  inlet: {type: neumann}
  tip: {type: catheter-tip}
  outlet: {type: neumann}
initial: {pressure: 0.0, velocity: 254.65}
solver: {order: 1, cfl: 0.9}
run: {t_end: 0.005, save_at: [0.0025]}
