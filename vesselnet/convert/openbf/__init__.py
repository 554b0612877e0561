r"""Convert openBF models into vesselnet networks.

openBF (github.com/INSIGNEO/openBF, Apache-2.0) describes a network in one
YAML file: ``blood``, ``solver`` and a ``network`` list of vessels joined by
numbered nodes (``sn`` -> ``tn``), all in SI units.  Two spellings of the
keys exist and both are read:

* **openBF 1.x** (up to v1.5, the ``test/*.yml`` cases): ``project name``,
  per vessel ``inlet: Q``, ``inlet file``, ``inlet number`` and
  ``outlet: wk3 | wk2 | reflection``, ``convergence tolerance``;
* **openBF 2.x** (underscores, the ``models/`` files at openBF HEAD):
  ``project_name``, one top-level ``inlet_file`` (default
  ``<project_name>_inlet.dat``; a vessel's own ``inlet file`` wins) imposed
  as a flow at node 1, ``convergence_tolerance``; an outlet is a windkessel
  when ``R1`` is non-zero, else a reflection ``Rt``.

A third dialect, jaxFlowSim's (numeric inlet/outlet codes, ``proj_name``,
``num_snapshots``, ``conv_tol``, no ``cycles``), is read with openBF 1.x's
defaults; :mod:`vesselnet.convert.openbf_dialects` detects the dialect,
documents its codes and maps a convergence tolerance to
``run.until_periodic``.  Relative inlet-table paths are looked for in the
model's folder and then in its ancestors.

The version is detected from these keys (or given as ``version="1"``/``"2"``);
it selects openBF's defaults.  :func:`convert_mapping` returns a vesselnet
network mapping (:mod:`vesselnet.io.document`, ``units: si``);
:func:`convert_file` writes it as YAML and copies the inlet tables beside it.

The package holds one idea per module:

* ``reader``: reading openBF's files: the model
  (:func:`read_model`), its key version (:func:`detect_version`), its inlet
  tables and the cycles of a run (:func:`converged_cycles`);
* ``laws``: openBF's tube and wall laws in
  vesselnet's terms (:func:`wall_thickness`, :func:`characteristic_impedance`);
* ``mapping``: the mapping of a model to a
  vesselnet network (:func:`convert_mapping`);
* ``writer``: the network file, its YAML text
  (:func:`dump_network`) and the copied inlet tables (:func:`convert_file`);
* ``shipped``: the networks of ``networks/``
  made by the converter (:data:`SHIPPED_NETWORKS`, :func:`regenerate_shipped`).

``python -m vesselnet.convert.openbf MODEL -o OUT`` converts one model,
``--regenerate`` rewrites the shipped networks.

What is converted, and how
--------------------------
===========================  ================================================================
openBF                       vesselnet
===========================  ================================================================
``label``, ``sn``, ``tn``    vessel ``name``; nodes ``n<sn>``, ``n<tn>``
``L``                        ``length``
``R0`` | ``Rp``, ``Rd``      ``radius`` (number, or ``{proximal, distal}`` when tapered);
                             1.x: ``R0`` wins over ``Rp``/``Rd``; 2.x: ``Rp`` wins, ``Rd``
                             defaults to ``Rp``
``M``                        ``cells = max(5, M, ceil(1000 L))`` (openBF's rule, also when
                             ``M`` is absent: cells of at most 1 mm)
``E``, ``h0``                ``wall`` (tube law below)
``Pext``                     ``reference_pressure`` (openBF's radii are given at ``P = Pext``)
                             and the initial pressure (openBF starts at ``A = A0``, ``u = 0``)
``gamma_profile``            ``friction: {profile: zeta}`` (friction ``-2 (zeta+2) pi mu Q/A``
                             per unit mass); default 9 in 1.x, 2 in 2.x
``blood: rho, mu``           ``blood: {density, viscosity}``
``Ccfl``                     ``solver: {order: 1, cfl: Ccfl}`` (0.9 if Ccfl is not in (0, 1])
``cycles``, ``jump``         ``run: {cycles, period: T, t_end: cycles * T}``; ``save_at``
                             = the ``jump`` times ``(cycles-1) T + k T/(jump-1)`` of the last
                             cycle (openBF's ``.last`` sampling); T = period of the first inlet
                             table
===========================  ================================================================

**Tube law.** openBF: ``P = Pext + b (sqrt(A/A0) - 1)`` with
``b = sqrt(pi) E h0 / ((1 - nu^2) sqrt(A0))``, ``nu = 1/2``, i.e.
``(4/3) sqrt(pi) E h0 / sqrt(A0)``.  vesselnet: ``p = p_ref + beta (sqrt(A) -
sqrt(A0))``, and ``wall: {young_modulus: E, thickness: h0}`` means ``beta = E h0
sqrt(pi) / A0``.  Hence vesselnet's ``beta = b / sqrt(A0) = (4/3) sqrt(pi) E h0 /
A0``, 4/3 times what ``{young_modulus: E, thickness: h0}`` would give:

* a uniform vessel gets ``wall: {beta: (4/3) sqrt(pi) E h0 / A0}`` (exact);
* in a tapered vessel ``beta`` varies with ``A0(x)``, which one ``beta`` cannot
  represent; it gets ``wall: {young_modulus: E / 0.75, thickness: h0}``, so that
  vesselnet's per-cell ``beta = E' h0 sqrt(pi) / A0(x)`` is openBF's.

**Wall thickness.** ``h0`` if given; otherwise openBF's empirical law (Avolio
1980) ``h = R (a e^{bR} + c e^{dR})``, ``a = 0.2802``, ``b = -505.3 /m``,
``c = 0.1324``, ``d = -11.14 /m`` (:func:`wall_thickness`), evaluated once per
vessel, since a vesselnet wall has one thickness:

* 1.x at ``R = (Rp + Rd)/2``, exactly what openBF 1.x does;
* 2.x at ``R = Rp``.  openBF 2.x evaluates the law per node at ``R0[i] = Rp +
  (Rd - Rp)/(M - 1) (i - 1) dx``; the slope is per cell *and* multiplied by dx,
  so ``R0`` stays within ``|Rd - Rp| dx`` of ``Rp``: in effect ``h(Rp)`` (the
  STARFiSh template of Boileau's ADAN56 also lists ``h(Rp)``).  The same slip
  makes openBF 2.x run tapered vessels as nearly uniform (``R ~ Rp``).  The
  converter keeps the linear taper ``Rp -> Rd`` that the model describes;
  ``strict_openbf=True`` gives the uniform ``Rp`` that openBF 2.x computes.

**Nodes** by the vessel ends meeting there:

* one end, an inlet: ``inflow {flow: {file: TABLE, period: T}}`` (``inlet: Q``)
  or ``pressure {pressure: ...}`` (1.x ``inlet: P``); ``T`` is the table's last
  time (openBF's cardiac period).  Several inlets are allowed (1.x), each with
  its own table and period; the run period is that of the first inlet vessel
  in file order, as in openBF 1.x;
* one end, an outlet: ``windkessel``, ``resistance`` or ``reflection`` (below);
* two or more ends: ``junction``.  openBF couples a conjunction (one vessel
  in, one out) with *total*-pressure continuity ``P + rho u^2/2`` (1.x
  ``solveConjunction``, 2.x ``join_vessels!``), bifurcations (1 in, 2 out) and
  anastomoses (2 in, 1 out) with *static* pressure: ``pressure: total`` for
  1-in/1-out nodes, ``pressure: static`` for all others.

**Outlets.**

* ``R1``, ``R2``, ``Cc`` -> ``windkessel {R1, C: Cc, R2, p_out: Pout}``;
  ``Pout`` defaults to 0 (openBF up to 1.5 hard-codes 0 and ignores ``Pout``).
* ``R2`` absent (2.x: or 0): the file gives the *total* peripheral resistance
  ``R_T`` in ``R1`` (the convention of Alastruey 2007 and Matthys 2007 and of
  openBF 1.x's ``outlet: wk2``): ``R1 = Z0``, ``R2 = R_T - Z0`` with ``Z0 = rho
  c0 / A0`` the characteristic impedance of the converted vessel's distal end,
  ``c0 = sqrt(beta sqrt(A0) / (2 rho))`` (:func:`characteristic_impedance`).
  openBF 2.x instead keeps ``R1`` and sets ``R2 = R1 - Z0`` (total ``2 R1 -
  Z0``); ``strict_openbf=True`` reproduces that.
* ``R1`` absent but ``R2`` given (1.x ``wk3``): ``R1 = Z0``.
* a compliance whose time constant ``R_T Cc`` is below 1e-3 of the period is a
  placeholder for a purely resistive outlet (Matthys 2007: ``Cc = 1e-13``,
  ``R_T Cc ~ 3e-4 s``): ``resistance {R: R_T, p_out}``.
* ``inlet_impedance_matching: true`` (2.x: openBF resets ``R1`` to the
  impedance of the current outlet area every step): ``R1 = Z0`` of the
  reference area, ``R2 = R1 + R2 - Z0``.
* ``Rt`` (``outlet: reflection``; 2.x when ``R1`` is 0) -> ``reflection
  {coefficient: Rt}``; 2.x default ``Rt = 0`` (non-reflecting).
* openBF starts a windkessel's capacitor at ``P_c = 0``; the converted one
  starts at the pressure of its vessel end (vesselnet's default), which only
  changes the transient.

**Checked against openBF.** With the networks of ``networks/openbf/`` (openBF
1.5's regression cases), vesselnet's last cycle matches openBF's ``.last``
files at mid-vessel to 0.3-1.5 % of the pulse pressure, and ADAN56 to a
median 0.44 % of the peak pressure (``networks/openbf/README.md``).

**Keys.** Unknown keys raise :class:`~vesselnet.errors.ConfigError` listing
every one (with ``file:line`` when read from a file); so do missing or invalid
values.  Read without a vesselnet counterpart: ``write_results``, ``jump``
(used for ``save_at``), ``convergence tolerance``, ``inlet number``,
``to_save``, ``initial_pressure`` (ignored by openBF too).  Accepted only at
their default (vesselnet has no visco-elastic wall): ``phi: 0``,
``visco-elastic: false``, ``initial_flow: 0``.  The misspelt ``gamma profile``
is read as the profile the author meant, though openBF itself ignores it
(``strict_openbf=True`` ignores it too).

>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "q.dat").write_text("0.0 1e-6\n0.5 2e-6\n1.0 1e-6\n")
>>> net = convert_mapping({
...     "project name": "tube", "blood": {"rho": 1060.0, "mu": 0.004},
...     "solver": {"Ccfl": 0.9, "cycles": 3, "convergence tolerance": 1.0},
...     "network": [{"label": "a", "sn": 1, "tn": 2, "L": 0.1, "R0": 0.01, "E": 4e5,
...                  "h0": 1e-3, "inlet": "Q", "inlet file": "q.dat", "inlet number": 1,
...                  "outlet": "reflection", "Rt": 0.0}]}, source_dir=d)
>>> v = net["vessels"][0]
>>> v["radius"], round(v["wall"]["beta"]), v["cells"], v["friction"]
(0.01, 3009011, 100, {'profile': 9.0})
>>> net["nodes"]["n1"]
{'type': 'inflow', 'flow': {'file': 'q.dat', 'period': 1.0}}
>>> net["nodes"]["n2"]
{'type': 'reflection', 'coefficient': 0.0}
>>> net["run"]["t_end"], len(net["run"]["save_at"])
(3.0, 100)
"""

from .laws import characteristic_impedance, wall_thickness
from .mapping import convert_mapping
from .reader import converged_cycles, detect_version, read_model
from .shipped import SHIPPED_NETWORKS, read_positions, regenerate_shipped
from .writer import convert_file, dump_network

__all__ = [
    "convert_mapping",
    "convert_file",
    "read_model",
    "detect_version",
    "wall_thickness",
    "characteristic_impedance",
    "dump_network",
    "SHIPPED_NETWORKS",
    "regenerate_shipped",
    "read_positions",
    "converged_cycles",
]
