r"""Code-to-code validation against openBF 1.x (issue 6).

The repository's reference data (``reference-data/``) hold openBF's own converged last cardiac cycle of
five networks (``reference-data/openbf-results-<case>/``, read their
READMEs): ``single-artery``, ``bifurcation``, ``conjunction``, ``aspirator``
and ``adan56``.  The networks converted from the same openBF models are
``networks/openbf/<case>.yaml`` (:mod:`vesselnet.convert.openbf`).  This
module runs them and compares.

What is compared
----------------
* **Run length.**  As many cycles as openBF ran (its ``<case>.conv``:
  "Converged after N iterations" is N + 1 cycles; the shipped networks'
  ``t_end``).
* **Scheme.**  ``solver.order`` 1 or 2; the Courant number is the network's
  (openBF's ``Ccfl = 0.9``) at order 1.  At order 2 the setting is
  :data:`ORDER2` (Courant number 0.5, the TVD bound of the forward-Euler
  stage, and the minmod limiter) unless ``cfl`` / ``limiter`` are given.  The
  limiter (minmod, MC, mc-smooth) and the Courant number (0.5, 0.7) change
  the mid-vessel errors by at most 0.02 percentage points (vesselnet's order 2
  is mesh-converged at openBF's cells, ``docs/validation.md`` finding 2), so
  the choice is the solver's default, not a fitted one.  Nothing else of the network is
  changed: its parameters are openBF's.
* **Sampling and phase.**  openBF writes row ``k`` of a ``.last`` file at the
  first step with ``t >= (N-1) T + k T/99``, so its rows are irregular.  Each
  row's phase is ``tau = t - (N-1) T`` and vesselnet's state is saved at
  exactly ``(N-1) T + tau`` of its own last cycle (no interpolation in time;
  the last row, ``tau`` a little above ``T``, is the start of the next cycle,
  so the run ends there).
* **Stations.**  openBF's columns 2-6 are the cells ``1, M/4, M/2, 3M/4, M``
  (1-based, rounded down) of its ``M`` cells; vesselnet's vessels have the
  same cells, and the stations are the same cells (:func:`stations`).  The
  reported errors are at mid-vessel (column 4), where neither code's
  boundary treatment writes the value (openBF's column 6 at a windkessel is
  not even consistent with its own tube law, see the ADAN56 README).

Error metrics (Boileau et al. 2015)
-----------------------------------
With ``P_i, Q_i`` vesselnet's and ``R_i, S_i`` openBF's pressure and flow at
the ``n`` sample times of the cycle:

.. math::

    E^{max}_P = \max_i \frac{|P_i - R_i|}{R_i}, \quad
    E^{rms}_P = \sqrt{\frac1n \sum_i \Big(\frac{P_i - R_i}{R_i}\Big)^2}, \quad
    E^{sys}_P = \frac{\max P - \max R}{\max R}, \quad
    E^{dias}_P = \frac{\min P - \min R}{\min R},

    E^{max}_Q = \frac{\max_i |Q_i - S_i|}{\max_j |S_j|}, \quad
    E^{rms}_Q = \sqrt{\frac1n \sum_i \Big(\frac{Q_i - S_i}{\max_j |S_j|}\Big)^2},

and the systolic and diastolic flow errors relative to ``max |S|`` as well
(Boileau divide by ``max S``; ``max |S|`` is the same for vessels whose peak
flow is forward and stays meaningful for the aspirator's outflow vessel).
Pressures are gauge pressures (openBF's ``Pext = 0``).  The conjunction and
aspirator oscillate around ``P = 0`` (non-reflecting outlets), where the
relative pressure error is meaningless: for them the pressure errors are
also given relative to the reference pulse pressure ``max R - min R``
(``p_max_pulse``, ``p_rms_pulse``), and that is the metric of their target.

Targets (issue 6): single artery and bifurcation ``E^max_P <= 0.3 %`` in every
vessel; ADAN56 median ``E^max_P <= 0.5 %`` and worst ``<= 3 %`` over its 77
vessels; conjunction and aspirator ``max |P - R| <= 1 %`` of the pulse
pressure.  :data:`TARGETS`.

Use
---
>>> from vesselnet.validation import openbf as vo
>>> ref = vo.load_reference("single-artery")            # doctest: +SKIP
>>> run = vo.run_case("single-artery", order=2)          # doctest: +SKIP
>>> errs = vo.compare(run, ref)                          # doctest: +SKIP
>>> round(errs[0].p_max * 100, 2)                        # doctest: +SKIP
0.35

``bench/validate_openbf.py`` runs every case at orders 1 and 2 and writes
``docs/validation.md`` with :func:`markdown_report` and the figures of
:func:`plot_sites`.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..convert.openbf import converged_cycles

__all__ = [
    "CASES", "PULSE_CASES", "BOILEAU_SITES", "TARGETS", "QUANTITIES", "MID", "ORDER2",
    "reference_dir", "networks_dir", "Reference", "load_reference", "stations",
    "network_mapping", "build_network", "CaseRun", "run_case", "Errors", "boileau_errors",
    "compare", "Summary", "summarise", "markdown_report", "markdown_summary",
    "markdown_vessels", "markdown_compact", "tube_law_residual", "plot_sites", "as_reference",
]

#: The openBF cases, in the order of the report.
CASES = ("single-artery", "bifurcation", "conjunction", "aspirator", "adan56")

#: Cases whose pressure oscillates around 0: errors relative to the pulse pressure.
PULSE_CASES = frozenset({"conjunction", "aspirator"})

#: Boileau et al.'s 12 ADAN56 comparison sites (vessel labels of the network).
BOILEAU_SITES = (
    "aortic_arch_I", "thoracic_aorta_III", "abdominal_aorta_V", "common_carotid_R", "renal_R",
    "common_iliac_R", "internal_carotid_R", "radial_R", "internal_iliac_R",
    "posterior_interosseous_R", "femoral_R_I", "anterior_tibial_R",
)

#: Quantities read from openBF's files (``<vessel>_<q>.last``) and their vesselnet names.
QUANTITIES = {"P": "p", "Q": "Q", "A": "A", "u": "u"}

#: Index of the mid-vessel station (openBF's column 4) among :func:`stations`.
MID = 2

#: The second-order setting of the validation: the solver's defaults (MUSCL + Heun, minmod,
#: Courant number 0.5 = the TVD bound of a forward-Euler MUSCL stage).  Chosen before comparing
#: and kept after the study of ``docs/validation.md`` (findings 1-2): MC, mc-smooth and
#: cfl 0.7 give the same single-artery, bifurcation, conjunction and aspirator errors to
#: <= 0.02 percentage points, and mc-smooth moves the ADAN56 median from 0.57 to 0.59 %.
ORDER2 = {"cfl": 0.5, "limiter": "minmod"}

#: Targets of issue 6: case -> [(metric, statistic over vessels, bound)].
TARGETS = {
    "single-artery": [("p_max", "worst", 0.003)],
    "bifurcation": [("p_max", "worst", 0.003)],
    "conjunction": [("p_max_pulse", "worst", 0.01)],
    "aspirator": [("p_max_pulse", "worst", 0.01)],
    "adan56": [("p_max", "median", 0.005), ("p_max", "worst", 0.03)],
}

_REPO = Path(__file__).resolve().parents[2]


def reference_dir(path=None) -> Path:
    """The ``reference-data`` folder: ``path``, ``$VESSELNET_REFERENCE_DATA`` or the
    repository's own ``reference-data/`` (shipped with its origin and licence notices)."""
    if path is not None:
        return Path(path)
    env = os.environ.get("VESSELNET_REFERENCE_DATA")
    return Path(env) if env else _REPO / "reference-data"


def networks_dir() -> Path:
    """``networks/openbf`` of the repository (the converted openBF cases)."""
    return _REPO / "networks" / "openbf"


def stations(cells: int) -> list[int]:
    """0-based cells of openBF's five ``.last`` columns for a vessel of ``cells`` cells.

    >>> stations(86), stations(85)
    ([0, 20, 42, 63, 85], [0, 20, 41, 62, 84])
    """
    M = int(cells)
    return [0, M // 4 - 1, M // 2 - 1, (3 * M) // 4 - 1, M - 1]


# --------------------------------------------------------------------------- reference

@dataclass
class Reference:
    """openBF's last cycle of one case.

    Attributes
    ----------
    case : str
    folder : Path
    cycles : int
        Cycles openBF ran (from its ``.conv``); the data are the last one.
    period : float
        Cardiac period [s] (of the first inlet, as in openBF).
    times : ndarray, shape (rows,)
        openBF's time column [s] (absolute).
    vessels : tuple of str
        Vessel labels in the order of the network.
    data : dict
        ``{vessel: {"P"|"Q"|"A"|"u": ndarray (rows, 5)}}`` -- the five stations.
    """

    case: str
    folder: Path
    cycles: int
    period: float
    times: np.ndarray
    vessels: tuple
    data: dict

    @property
    def phase(self) -> np.ndarray:
        """``tau = t - (cycles - 1) T`` of every row [s]."""
        return self.times - (self.cycles - 1) * self.period


def _mapping(case: str) -> dict:
    from ..io.strict_yaml import load_located

    path = networks_dir() / f"{case}.yaml"
    data, _ = load_located(path.read_text(encoding="utf-8"), str(path))
    return dict(data)


def _period(mapping) -> float:
    first = mapping["vessels"][0]["from"]
    return float(mapping["nodes"][first]["flow"]["period"])


def load_reference(case: str, reference=None) -> Reference:
    """Read openBF's ``.last`` files of ``case`` (P, Q, A, u of every vessel).

    Raises
    ------
    FileNotFoundError
        If the reference data are not there (see :func:`reference_dir`).
    """
    if case not in CASES:
        raise ValueError(f"unknown case {case!r}; one of {', '.join(CASES)}")
    folder = reference_dir(reference) / f"openbf-results-{case}"
    if not folder.is_dir():
        raise FileNotFoundError(f"openBF reference results not found: {folder} "
                                f"(set VESSELNET_REFERENCE_DATA)")
    mapping = _mapping(case)
    names = tuple(v["name"] for v in mapping["vessels"])
    data, times = {}, None
    for name in names:
        data[name] = {}
        for q in QUANTITIES:
            table = np.loadtxt(folder / f"{name}_{q}.last")
            if times is None:
                times = table[:, 0]
            elif not np.array_equal(table[:, 0], times):
                raise ValueError(f"{folder}/{name}_{q}.last: time column differs from the others")
            data[name][q] = table[:, 1:6]
    return Reference(case, folder, converged_cycles(folder / f"{case}.conv"), _period(mapping),
                     times, names, data)


# --------------------------------------------------------------------------- running

def network_mapping(case: str, order: int = 2, cfl: float | None = None,
                    limiter: str | None = None, refine: int = 1,
                    stepping: str | None = None, relaxation: str | None = None) -> dict:
    """The shipped network of ``case`` with ``solver: {order, cfl, limiter}`` set (nothing else
    changed).  At order 2, ``cfl`` and ``limiter`` default to :data:`ORDER2`; at order 1 the
    network's Courant number is kept and ``limiter`` is ignored.  ``refine`` > 1 multiplies
    every vessel's cells (a self-convergence diagnostic, :func:`run_case`).  ``stepping``
    (order 2) sets ``solver.stepping``; ``hancock`` defaults to its Courant number 0.9.
    ``relaxation`` sets ``solver.relaxation`` (a study; default the network's, ``global``)."""
    mapping = _mapping(case)
    if int(refine) != 1:
        mapping["vessels"] = [dict(v, cells=int(v["cells"]) * int(refine))
                              for v in mapping["vessels"]]
    solver = dict(mapping.get("solver") or {})
    solver["order"] = int(order)
    if cfl is not None:
        solver["cfl"] = float(cfl)
    elif order != 1:
        solver["cfl"] = 0.9 if stepping == "hancock" else float(ORDER2["cfl"])
    if order != 1:
        solver["limiter"] = str(limiter if limiter is not None else ORDER2["limiter"])
        if stepping is not None:
            solver["stepping"] = str(stepping)
    if relaxation is not None:
        solver["relaxation"] = str(relaxation)
    mapping["solver"] = solver
    return mapping


def build_network(case: str, order: int = 2, cfl: float | None = None,
                  limiter: str | None = None, refine: int = 1, stepping: str | None = None,
                  relaxation: str | None = None):
    """:class:`vesselnet.Network` of ``case`` (inlet tables from ``networks/openbf``)."""
    from ..io.document import load_document
    from ..network import Network

    doc = load_document(network_mapping(case, order, cfl, limiter, refine, stepping, relaxation),
                        base_dir=networks_dir())
    return Network.from_document(doc)


@dataclass
class CaseRun:
    """vesselnet's last cycle of one case, sampled like openBF's files.

    ``data`` is ``{vessel: {"P"|"Q"|"A"|"u": ndarray (rows, 5)}}`` at the
    phases ``phase`` of the reference rows and the cells :func:`stations`.
    """

    case: str
    order: int
    cfl: float
    cycles: int
    period: float
    phase: np.ndarray
    vessels: tuple
    data: dict
    stats: dict = field(default_factory=dict)
    limiter: str = ""

    def save(self, path) -> Path:
        """Write to an ``.npz`` file (``load`` reads it back)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {"phase": self.phase}
        for v in self.vessels:
            for q in QUANTITIES:
                arrays[f"{v}/{q}"] = self.data[v][q]
        meta = {"case": self.case, "order": self.order, "cfl": self.cfl, "cycles": self.cycles,
                "period": self.period, "vessels": list(self.vessels), "stats": self.stats,
                "limiter": self.limiter}
        np.savez_compressed(path, meta=np.array(json.dumps(meta)), **arrays)
        return path

    @classmethod
    def load(cls, path) -> "CaseRun":
        with np.load(path) as z:
            meta = json.loads(str(z["meta"]))
            data = {v: {q: z[f"{v}/{q}"] for q in QUANTITIES} for v in meta["vessels"]}
            return cls(meta["case"], meta["order"], meta["cfl"], meta["cycles"], meta["period"],
                       z["phase"], tuple(meta["vessels"]), data, meta["stats"],
                       meta.get("limiter", ""))


def run_case(case: str, order: int = 2, *, cfl: float | None = None, limiter: str | None = None,
             cycles: int | None = None, refine: int = 1, reference=None,
             ref: Reference | None = None, progress: bool = False,
             stepping: str | None = None, relaxation: str | None = None) -> CaseRun:
    """Run ``case`` for openBF's number of cycles and sample it at openBF's rows and stations.

    Parameters
    ----------
    case : str
        One of :data:`CASES`.
    order : int
        ``solver.order``.
    cfl : float, optional
        Courant number; default the network's at order 1, ``ORDER2["cfl"]`` (0.5) at order 2.
    limiter : str, optional
        ``solver.limiter`` at order 2 (``minmod``, ``mc``, ``mc-smooth``); default
        ``ORDER2["limiter"]`` (minmod).  Ignored at order 1.
    cycles : int, optional
        Cycles to run; default as many as openBF ran (a shorter run is
        sampled in its own last cycle at the reference phases).
    refine : int
        Diagnostic: run on ``refine`` times openBF's cells (self-convergence).  The stations
        are then the centres of openBF's station cells, interpolated linearly between the
        two nearest fine cells (the fine cell itself for odd ``refine``).
    reference, ref
        The reference-data folder, or the :class:`Reference` already read.
    progress : bool
        Progress bar.
    stepping : str, optional
        ``solver.stepping`` at order 2 (``heun``, ``hancock``); default the network's.
    relaxation : str, optional
        ``solver.relaxation`` (``global``, ``local``); default the network's (a study).
    """
    from ..simulation import simulate

    ref = ref if ref is not None else load_reference(case, reference)
    net = build_network(case, order, cfl, limiter, refine, stepping, relaxation)
    cycles = int(cycles) if cycles is not None else ref.cycles
    T = ref.period
    start = (cycles - 1) * T
    times = start + ref.phase
    t_end = max(cycles * T, float(times[-1]))
    res = simulate(net, t_end=t_end, save_at=list(times), progress=progress)
    saved = np.asarray(res.times)
    rows = np.searchsorted(saved, times - 1e-9 * t_end)
    if not np.allclose(saved[rows], times, rtol=0.0, atol=1e-9 * t_end):
        raise RuntimeError("saved times do not match the requested sample times")
    data = {}
    k = int(refine)
    for v in net.vessels:
        if k == 1:
            cells = stations(v.cells)
            data[v.name] = {q: np.asarray(res.field(v.name, name))[rows][:, cells]
                            for q, name in QUANTITIES.items()}
            continue
        # openBF's station cell c covers fine cells k c .. k c + k - 1; its centre is
        # fine position k c + (k - 1)/2
        pos = np.array([k * c + 0.5 * (k - 1) for c in stations(v.cells // k)])
        lo = np.floor(pos).astype(int)
        hi = np.minimum(lo + 1, v.cells - 1)
        w = pos - lo
        data[v.name] = {}
        for q, name in QUANTITIES.items():
            f = np.asarray(res.field(v.name, name))[rows]
            data[v.name][q] = (1 - w) * f[:, lo] + w * f[:, hi]
    stats = {k: (float(x) if isinstance(x, (int, float, np.floating, np.integer)) else x)
             for k, x in res.stats.items() if isinstance(x, (int, float, np.floating, np.integer))}
    used = str(net.solver.get("limiter", "minmod")) if order != 1 else ""
    return CaseRun(case, int(order), float(net.solver.get("cfl", 0.9)), cycles, T,
                   np.asarray(ref.phase, float), tuple(v.name for v in net.vessels), data, stats,
                   used)


# --------------------------------------------------------------------------- errors

@dataclass
class Errors:
    """Boileau et al.'s errors of one vessel at one station (fractions, not %).

    ``p_*`` relative to the local reference pressure (``p_sys``/``p_dias``
    to its maximum/minimum), ``p_*_pulse`` to the reference pulse pressure,
    ``q_*`` to the reference peak flow ``max |S|``; ``dp_max``, ``dp_mean``
    [Pa] are the largest and the mean pressure difference.
    """

    vessel: str
    station: int
    p_max: float
    p_rms: float
    p_sys: float
    p_dias: float
    p_max_pulse: float
    p_rms_pulse: float
    q_max: float
    q_rms: float
    q_sys: float
    q_dias: float
    dp_max: float
    dp_mean: float


def boileau_errors(p, p_ref, q, q_ref, vessel: str = "", station: int = MID) -> Errors:
    """:class:`Errors` of the series ``p, q`` against ``p_ref, q_ref`` (same sample times).

    >>> r = np.array([10.0, 12.0, 11.0]); s = np.array([1.0, 2.0, -1.0])
    >>> e = boileau_errors(r * 1.01, r, s + 0.02, s)
    >>> round(e.p_max, 6), round(e.q_max, 6), round(e.p_max_pulse, 6)
    (0.01, 0.01, 0.06)
    """
    p, p_ref, q, q_ref = (np.asarray(x, float) for x in (p, p_ref, q, q_ref))
    dp = p - p_ref
    rel = dp / p_ref
    pulse = float(np.ptp(p_ref))
    qpeak = float(np.max(np.abs(q_ref)))
    dq = (q - q_ref) / qpeak
    return Errors(
        vessel=vessel, station=int(station),
        p_max=float(np.max(np.abs(rel))), p_rms=float(np.sqrt(np.mean(rel**2))),
        p_sys=float((p.max() - p_ref.max()) / p_ref.max()),
        p_dias=float((p.min() - p_ref.min()) / p_ref.min()),
        p_max_pulse=float(np.max(np.abs(dp)) / pulse),
        p_rms_pulse=float(np.sqrt(np.mean(dp**2)) / pulse),
        q_max=float(np.max(np.abs(dq))), q_rms=float(np.sqrt(np.mean(dq**2))),
        q_sys=float((q.max() - q_ref.max()) / qpeak),
        q_dias=float((q.min() - q_ref.min()) / qpeak),
        dp_max=float(dp[np.argmax(np.abs(dp))]), dp_mean=float(dp.mean()),
    )


def compare(run: CaseRun, ref: Reference, station: int = MID, *,
            shift: float = 0.0) -> list[Errors]:
    """Errors of every vessel at ``station`` (default mid-vessel).

    ``shift`` [s] is a diagnostic: compare vesselnet's cycle at phase
    ``tau + shift`` (interpolated periodically in time) with openBF's row at
    ``tau``; 0 (the default) is the plain phase alignment.
    """
    out = []
    for v in ref.vessels:
        sim = run.data[v]
        p, q = sim["P"][:, station], sim["Q"][:, station]
        if shift:
            p, q = (_shifted(run.phase, x, run.period, shift) for x in (p, q))
        out.append(boileau_errors(p, ref.data[v]["P"][:, station], q,
                                  ref.data[v]["Q"][:, station], v, station))
    return out


def as_reference(run: CaseRun, ref: Reference) -> Reference:
    """A vesselnet run in the place of openBF's data (same rows), for :func:`compare`.

    Self-convergence: ``compare(coarse, as_reference(fine, ref))`` is the distance of a run
    from a refined one (``run_case(..., refine=k)``) in the same metrics.
    """
    if len(run.phase) != len(ref.phase) or not np.allclose(run.phase, ref.phase, atol=1e-12):
        raise ValueError("the run is not sampled at the reference rows")
    return Reference(ref.case, ref.folder, run.cycles, run.period, ref.times, ref.vessels,
                     run.data)


def _shifted(phase, x, T, shift):
    keep = phase < T  # the last row (phase >= T) repeats the first phase
    tau, y = phase[keep], x[keep]
    return np.interp((phase + shift) % T, tau, y, period=T)


# --------------------------------------------------------------------------- summary

@dataclass
class Summary:
    """One case at one order: the statistics over vessels of the mid-vessel errors."""

    case: str
    order: int
    cfl: float
    cycles: int
    vessels: int
    p_max_median: float
    p_max_worst: float
    p_max_worst_vessel: str
    p_rms_median: float
    p_max_pulse_median: float
    p_max_pulse_worst: float
    q_max_median: float
    q_max_worst: float
    q_rms_median: float
    wall_time: float
    steps: int
    targets: list
    passed: bool
    limiter: str = ""


def _stat(values, how):
    return float(np.median(values)) if how == "median" else float(np.max(values))


def summarise(run: CaseRun, errors: list[Errors]) -> Summary:
    """:class:`Summary` of a run's :func:`compare` errors, with :data:`TARGETS` checked."""
    pm = np.array([e.p_max for e in errors])
    pp = np.array([e.p_max_pulse for e in errors])
    qm = np.array([e.q_max for e in errors])
    targets, ok = [], True
    for metric, how, bound in TARGETS.get(run.case, []):
        value = _stat([getattr(e, metric) for e in errors], how)
        targets.append({"metric": metric, "statistic": how, "bound": bound, "value": value,
                        "met": bool(value <= bound)})
        ok &= value <= bound
    return Summary(
        case=run.case, order=run.order, cfl=run.cfl, cycles=run.cycles, vessels=len(errors),
        p_max_median=float(np.median(pm)), p_max_worst=float(pm.max()),
        p_max_worst_vessel=errors[int(np.argmax(pm))].vessel,
        p_rms_median=float(np.median([e.p_rms for e in errors])),
        p_max_pulse_median=float(np.median(pp)), p_max_pulse_worst=float(pp.max()),
        q_max_median=float(np.median(qm)), q_max_worst=float(qm.max()),
        q_rms_median=float(np.median([e.q_rms for e in errors])),
        wall_time=float(run.stats.get("wall_time", float("nan"))),
        steps=int(run.stats.get("steps", 0)), targets=targets, passed=bool(ok),
        limiter=getattr(run, "limiter", "") or "")


def summary_dict(s: Summary) -> dict:
    return asdict(s)


# --------------------------------------------------------------------------- report

def _pc(x, digits=2):
    return f"{100 * x:.{digits}f}"


def _spc(x, digits=2):
    return f"{100 * x:+.{digits}f}"


def markdown_summary(summaries: list[Summary]) -> str:
    """The per-case table (one row per case and order)."""
    head = ("| case | order (cfl, limiter) | cycles | vessels | E_P^max median / worst [%] | worst vessel "
            "| E_P^rms median [%] | max\\|Δp\\|/pulse worst [%] | E_Q^max median / worst [%] "
            "| E_Q^rms median [%] | target | met | run time [s] |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = [head]
    for s in summaries:
        tgt = "; ".join(f"{t['statistic']} {t['metric']} ≤ {_pc(t['bound'], 1)} % "
                        f"({_pc(t['value'])} %)" for t in s.targets)
        rows.append(
            f"| {s.case} | {s.order} ({s.cfl:g}{', ' + s.limiter if s.limiter else ''}) | "
            f"{s.cycles} | {s.vessels} | "
            f"{_pc(s.p_max_median)} / {_pc(s.p_max_worst)} | {s.p_max_worst_vessel} | "
            f"{_pc(s.p_rms_median, 3)} | {_pc(s.p_max_pulse_worst)} | "
            f"{_pc(s.q_max_median)} / {_pc(s.q_max_worst)} | {_pc(s.q_rms_median, 3)} | {tgt} | "
            f"{'yes' if s.passed else '**no**'} | {s.wall_time:.1f} |")
    return "\n".join(rows)


def markdown_vessels(errors_by_order: dict, vessels=None) -> str:
    """Per-vessel table: ``errors_by_order`` is ``{order: [Errors, ...]}`` of one case."""
    orders = sorted(errors_by_order)
    by = {o: {e.vessel: e for e in errors_by_order[o]} for o in orders}
    names = list(vessels) if vessels is not None else [e.vessel for e in errors_by_order[orders[0]]]
    cols = ["E_P^max", "E_P^rms", "E_P^sys", "E_P^dias", "max\\|Δp\\|/pulse", "E_Q^max", "E_Q^rms",
            "E_Q^sys", "E_Q^dias"]
    head = "| vessel | order | " + " | ".join(c + " [%]" for c in cols) + " | max Δp [Pa] | mean Δp [Pa] |"
    rows = [head, "|" + "---|" * (len(cols) + 4)]
    for n in names:
        for o in orders:
            e = by[o][n]
            rows.append(
                f"| {n} | {o} | {_pc(e.p_max)} | {_pc(e.p_rms, 3)} | {_spc(e.p_sys)} | "
                f"{_spc(e.p_dias)} | {_pc(e.p_max_pulse)} | {_pc(e.q_max)} | {_pc(e.q_rms, 3)} | "
                f"{_spc(e.q_sys)} | {_spc(e.q_dias)} | {e.dp_max:+.1f} | {e.dp_mean:+.2f} |")
    return "\n".join(rows)


def markdown_compact(errors_by_order: dict) -> str:
    """One row per vessel: E_P^max, E_P^rms and E_Q^max of every order (``{order: [Errors]}``)."""
    orders = sorted(errors_by_order)
    by = {o: {e.vessel: e for e in errors_by_order[o]} for o in orders}
    cols = [f"{m} o{o} [%]" for m in ("E_P^max", "E_P^rms", "E_Q^max") for o in orders]
    rows = ["| vessel | " + " | ".join(cols) + " |", "|" + "---|" * (len(cols) + 1)]
    for e0 in errors_by_order[orders[0]]:
        n = e0.vessel
        vals = ([_pc(by[o][n].p_max) for o in orders] + [_pc(by[o][n].p_rms, 3) for o in orders]
                + [_pc(by[o][n].q_max) for o in orders])
        rows.append(f"| {n} | " + " | ".join(vals) + " |")
    return "\n".join(rows)


def tube_law_residual(case: str, ref: Reference | None = None) -> float:
    """``max |p(A_ref) - P_ref| / pulse`` at mid-vessel over the vessels of ``case``.

    vesselnet's tube law applied to openBF's own areas: round-off (about
    1e-15) when the converted wall constants (``beta``, ``A0``, reference
    pressure) are exactly openBF's.
    """
    ref = ref if ref is not None else load_reference(case)
    net = build_network(case, 1)
    worst = 0.0
    for v in net.vessels:
        cell = stations(v.cells)[MID]
        A0, beta = float(v.reference_area()[cell]), float(v.stiffness()[cell])
        A, P = ref.data[v.name]["A"][:, MID], ref.data[v.name]["P"][:, MID]
        p = v.reference_pressure + beta * (np.sqrt(A) - np.sqrt(A0))
        worst = max(worst, float(np.max(np.abs(p - P)) / np.ptp(P)))
    return worst


def markdown_report(summaries: list[Summary], errors: dict) -> str:
    """Tables of :func:`markdown_summary` and, per case, :func:`markdown_vessels`.

    ``errors`` is ``{case: {order: [Errors, ...]}}``.
    """
    parts = [markdown_summary(summaries)]
    for case in CASES:
        if case not in errors:
            continue
        if case == "adan56":
            parts.append(f"### adan56: Boileau's 12 sites\n\n"
                         + markdown_vessels(errors[case], BOILEAU_SITES))
            parts.append("### adan56: every vessel (mid-vessel)\n\n<details><summary>77 "
                         "vessels</summary>\n\n" + markdown_compact(errors[case])
                         + "\n\n</details>")
        else:
            parts.append(f"### {case}\n\n" + markdown_vessels(errors[case]))
    return "\n\n".join(parts)


def plot_sites(runs: dict, ref: Reference, path, *, quantity: str = "P", sites=BOILEAU_SITES,
               station: int = MID, title: str | None = None):
    """Overlay vesselnet (one line per run of ``runs = {label: CaseRun}``) and openBF.

    Pressure in mmHg, flow in ml/s, over the phase of the last cycle; one panel
    per site (3 x 4 for Boileau's 12 ADAN56 sites).  Writes ``path`` (PNG).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scale, unit = (1 / 133.322, "p [mmHg]") if quantity == "P" else (1e6, "Q [ml/s]")
    sites = list(sites)
    ncol = 4 if len(sites) > 3 else len(sites)
    nrow = -(-len(sites) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.2 * ncol, 2.5 * nrow), squeeze=False,
                             sharex=True)
    styles = ["-", "--", ":", "-."]
    for k, site in enumerate(sites):
        ax = axes[k // ncol][k % ncol]
        r = ref.data[site][quantity][:, station] * scale
        ax.plot(ref.phase, r, color="k", lw=2.4, alpha=0.35, label="openBF 1.x")
        for j, (label, run) in enumerate(runs.items()):
            ax.plot(run.phase, run.data[site][quantity][:, station] * scale, styles[j % 4],
                    lw=1.0, label=label)
        ax.set_title(site, fontsize=9)
        ax.tick_params(labelsize=7)
        if k % ncol == 0:
            ax.set_ylabel(unit, fontsize=8)
        if k // ncol == nrow - 1:
            ax.set_xlabel("t − (N−1)T [s]", fontsize=8)
    for k in range(len(sites), nrow * ncol):
        axes[k // ncol][k % ncol].axis("off")
    axes[0][0].legend(fontsize=7, loc="best")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
