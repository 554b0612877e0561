name: occlusion-aspiration
description: >
  Paper Fig. 5, right: the occlusion experiment of occlusion-untreated.yaml during
  aspiration thrombectomy, with a catheter of radius R_c = 0.1 cm in the proximal
  segment and constant suction w = -1000 cm/s.  Expect a temporarily increased
  pressure: from about 0.1 s a region of high pressure (up to about 119 mmHg, against
  86 mmHg untreated) and high flow spreads upstream from the tip, but it collapses at
  about 0.27 s, so the high-pressure period ends earlier than in the untreated vessel
  and the pressure stays lower afterwards.  Caveat: in that phase the flow in the
  catheterised segment near the inlet is supercritical (u/c up to about 1.14), where a
  single prescribed pressure does not determine the inflow state.  Saved every 0.005 s.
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
    catheter: {radius: 0.1, velocity: -1000.0}
  - name: distal
    from: tip
    to: outlet
    length: 5.0
    radius: 0.5
    wall: {young_modulus: 3.0e+6, thickness: 0.05}
    cells: 400
nodes:
  inlet: {type: pressure, pressure: {expression: "8e4*sin(2*pi*t)"}}
  tip: {type: catheter-tip}
  outlet: {type: reflection, coefficient: 0.8}
initial: {pressure: 0.0, velocity: 254.65}
solver: {order: 1, cfl: 0.9}
run:
  t_end: 0.5
  save_at: [
    0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06,
    0.065, 0.07, 0.075, 0.08, 0.085, 0.09, 0.095, 0.1, 0.105, 0.11, 0.115, 0.12,
    0.125, 0.13, 0.135, 0.14, 0.145, 0.15, 0.155, 0.16, 0.165, 0.17, 0.175, 0.18,
    0.185, 0.19, 0.195, 0.2, 0.205, 0.21, 0.215, 0.22, 0.225, 0.23, 0.235, 0.24,
    0.245, 0.25, 0.255, 0.26, 0.265, 0.27, 0.275, 0.28, 0.285, 0.29, 0.295, 0.3,
    0.305, 0.31, 0.315, 0.32, 0.325, 0.33, 0.335, 0.34, 0.345, 0.35, 0.355, 0.36,
    0.365, 0.37, 0.375, 0.38, 0.385, 0.39, 0.395, 0.4, 0.405, 0.41, 0.415, 0.42,
    0.425, 0.43, 0.435, 0.44, 0.445, 0.45, 0.455, 0.46, 0.465, 0.47, 0.475, 0.48,
    0.485, 0.49, 0.495]
