# Converted by vesselnet.convert.openbf from the openBF model shared/reference-data/openbf-results-single-artery/single-artery.yml.
# Inlet tables: single-artery_inlet.dat (copied beside this file).
name: single-artery
description: >-
  openBF's regression case test/single-artery (openBF 1.5, Apache-2.0): one vessel (upper
  thoracic aorta geometry) with a periodic inflow and a three-element windkessel. openBF's
  converged last cycle is in shared/reference-data/openbf-results-single-artery (code-to-code
  reference; compare at mid-vessel).

  openBF 1.x model 'single-artery'
  (shared/reference-data/openbf-results-single-artery/single-artery.yml): 1 vessel; nodes: 1
  inflow, 1 windkessel. Tube law p = p_ref + beta (sqrt(A) - sqrt(A0)) with openBF's beta =
  (4/3) sqrt(pi) E h0 / A0; h0 from openBF's wall law at (Rp+Rd)/2 where not given. Run: 100
  cycles of T = 0.955 s; save_at = the last cycle.
units: si
blood: {density: 1060.0, viscosity: 0.004}
initial: {pressure: 0.0, velocity: 0.0}
vessels:
  - name: A1
    from: n1
    to: n2
    length: 0.2414
    radius: 0.00987
    wall: {beta: 2532814.236594321}
    cells: 242
    friction: {profile: 9.0}
nodes:
  n1: {type: inflow, flow: {file: single-artery_inlet.dat, period: 0.955}}
  n2: {type: windkessel, R1: 11700000.0, C: 1.0163e-08, R2: 112000000.0, p_out: 0.0}
solver: {order: 1, cfl: 0.9}
run:
  t_end: 95.5
  save_at: [94.545, 94.5546464646, 94.5642929293, 94.5739393939, 94.5835858586, 94.5932323232,
            94.6028787879, 94.6125252525, 94.6221717172, 94.6318181818, 94.6414646465,
            94.6511111111, 94.6607575758, 94.6704040404, 94.6800505051, 94.6896969697,
            94.6993434343, 94.708989899, 94.7186363636, 94.7282828283, 94.7379292929,
            94.7475757576, 94.7572222222, 94.7668686869, 94.7765151515, 94.7861616162,
            94.7958080808, 94.8054545455, 94.8151010101, 94.8247474747, 94.8343939394,
            94.844040404, 94.8536868687, 94.8633333333, 94.872979798, 94.8826262626,
            94.8922727273, 94.9019191919, 94.9115656566, 94.9212121212, 94.9308585859,
            94.9405050505, 94.9501515152, 94.9597979798, 94.9694444444, 94.9790909091,
            94.9887373737, 94.9983838384, 95.008030303, 95.0176767677, 95.0273232323,
            95.036969697, 95.0466161616, 95.0562626263, 95.0659090909, 95.0755555556,
            95.0852020202, 95.0948484848, 95.1044949495, 95.1141414141, 95.1237878788,
            95.1334343434, 95.1430808081, 95.1527272727, 95.1623737374, 95.172020202,
            95.1816666667, 95.1913131313, 95.200959596, 95.2106060606, 95.2202525253,
            95.2298989899, 95.2395454545, 95.2491919192, 95.2588383838, 95.2684848485,
            95.2781313131, 95.2877777778, 95.2974242424, 95.3070707071, 95.3167171717,
            95.3263636364, 95.336010101, 95.3456565657, 95.3553030303, 95.3649494949,
            95.3745959596, 95.3842424242, 95.3938888889, 95.4035353535, 95.4131818182,
            95.4228282828, 95.4324747475, 95.4421212121, 95.4517676768, 95.4614141414,
            95.4710606061, 95.4807070707, 95.4903535354, 95.5]
