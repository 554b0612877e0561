"""Validation on the shipped arterial trees (issue 3): volume balance, CCA periodicity, bad input.

* **Whole-network volume balance** on ADAN56 (``networks/boileau2015/adan56.yaml``: 77 segments,
  46 junctions of both pressure types, 31 Windkessels) and the Circle of Willis
  (``networks/alastruey2007/circle_of_willis.yaml``: closed loops, 11 Windkessels).  Each vessel
  starts at its own pressure and velocity, so every junction and outlet carries flow from the
  first step.  The scheme is stepped by hand (:class:`conftest.VolumeBalance`) for a few hundred
  steps; the inflow face flux must be the inlet signal ``Q_in(t_n)`` exactly, and

      ``V(T) - V(0) = sum_n dt_n (Q_in(t_n) - sum_outlets Q_out)``

  with ``Q_out`` the outlet face fluxes, to round-off.
* **Boileau's common carotid** (``networks/boileau2015/cca.yaml``, full resolution, 126 cells)
  run with ``until_periodic`` reaches a periodic state in a few cycles of 1.1 s; there the mean
  pressure at the outlet is ``p_out + mean(Q_in) (R1 + R2)`` (the Windkessel's mean relation,
  with the mean outflow equal to the mean inflow once the vessel volume is periodic).
* **Bad input** in a network file: a missing inlet table, a table with non-increasing times,
  zero or negative resistances and compliances -- each a ``ConfigError`` naming the network
  file, its line, the node and the parameter (the data file and its line for the table).  (Wrong
  end counts, disconnected parts and self-loops are covered in ``test_document.py`` and
  ``test_boundaries.py``.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

import vesselnet
from conftest import ROOT, VolumeBalance
from vesselnet.errors import ConfigError

BOILEAU = ROOT / "networks" / "boileau2015"
WILLIS = ROOT / "networks" / "alastruey2007"


def _mapping(path):
    """The network file as a mapping, its table paths made absolute."""
    d = yaml.safe_load(path.read_text())
    for spec in d["nodes"].values():
        for value in spec.values():
            if isinstance(value, dict) and "file" in value:
                value["file"] = str(path.parent / value["file"])
    return d


def _perturbed(path):
    """The network with every vessel at its own initial pressure (+- 20 %) and velocity."""
    d = _mapping(path)
    p0 = d.get("initial", {}).get("pressure", 0.0) or 10_000.0
    for k, v in enumerate(d["vessels"]):
        v["initial"] = {"pressure": p0 * (1.0 + 0.2 * math.sin(1.7 * k)),
                        "velocity": 0.2 * math.cos(2.3 * k)}
    return vesselnet.load_network(d)


# --------------------------------------------------------------------------- volume balance

def _balance(net, steps):
    vb = VolumeBalance(net)
    inflow = []  # (cell, orientation, signal)
    for b in vb.layout.batches:
        if b.condition.type_name == "inflow":
            for j, sig in enumerate(b.condition.params["flow"]):
                inflow.append((int(b.cell[j, 0]), int(b.orientation[j, 0]), sig))
    assert inflow
    V_in = 0.0
    for _ in range(steps):
        t = vb.t
        dt, _ = vb.step()
        FL, FR = vb.scheme._FL, vb.scheme._FR
        for cell, s, sig in inflow:
            F = FL[0, cell] if s > 0 else FR[0, cell]
            assert F == s * sig(t), (t, F, sig(t))  # the signal's volume, exactly
            V_in += dt * sig(t)
    V_out = V_in - vb.expected  # through the outlets (Windkessels)
    return vb, V_in, V_out


@pytest.mark.parametrize("path", [BOILEAU / "adan56.yaml", WILLIS / "circle_of_willis.yaml"],
                         ids=["adan56", "circle-of-willis"])
def test_whole_network_volume_balance(path):
    net = _perturbed(path)
    vb, V_in, V_out = _balance(net, steps=300)
    types = {n.type for n in net.nodes.values()}
    assert {"inflow", "windkessel", "junction"} <= types
    assert V_in > 0 and abs(V_out) > 1e-3 * abs(vb.volume() - vb.V0)  # the outlets do work
    # measured: |defect| / V0 = 1.6e-18 (ADAN56), 4e-17 (Circle of Willis); 1e-15 and 1.5e-14
    # of the volume that went in and out
    assert abs(vb.defect) <= 1e-14 * vb.V0, (vb.defect, vb.V0, V_in, V_out)


# --------------------------------------------------------------------------- the common carotid

def test_cca_periodic_mean_pressure_is_mean_inflow_times_resistance():
    d = _mapping(BOILEAU / "cca.yaml")
    L = d["vessels"][0]["length"]
    name = d["vessels"][0]["name"]
    period = 1.1
    d["run"] = {"cycles": 10, "period": period, "probe_interval": 1e-3,
                "probes": [{"vessel": name, "position": 0.0}, {"vessel": name, "position": L}],
                "until_periodic": {"tolerance": 1e-4, "quantity": "p"}}
    net = vesselnet.load_network(d)
    res = vesselnet.simulate(net)
    st = res.stats
    # measured: d_k = 0.12, 6.1e-3, 6.2e-4, 6.3e-5 -> periodic after 5 cycles (5.5 s)
    assert st["converged"] and st["cycles"] <= 6, st
    assert st["periodicity"][-1] < 1e-4

    table = np.loadtxt(BOILEAU / "cca_inlet.dat")
    assert table[0, 0] == 0.0 and table[-1, 0] == pytest.approx(period)
    Q_mean = np.trapezoid(table[:, 1], table[:, 0]) / period  # the interpolant's mean [m^3/s]
    wk = net.nodes["n2"].params
    expected = wk["p_out"] + Q_mean * (wk["R1"] + wk["R2"])

    def cycle_mean(position, quantity):
        t, x = res.probe(name, position, quantity)
        last = t >= st["t_end"] - period - 1e-9
        return np.trapezoid(x[last], t[last]) / (t[last][-1] - t[last][0])

    p_out = cycle_mean(L, "p")  # last cell centre, half a cell from the outlet
    # measured: p_mean = 13770.3 Pa vs Q (R1 + R2) = 13769.9 Pa, relative 2.5e-5
    assert p_out == pytest.approx(expected, rel=2e-4), (p_out, expected)
    # the inlet is higher by the viscous drop, about Poiseuille's 8 pi mu L Q / A^2
    # (measured 86.9 Pa; 91 Pa at the mean area)
    A = 0.5 * (cycle_mean(0.0, "A") + cycle_mean(L, "A"))
    poiseuille = 8 * math.pi * net.blood.viscosity * L * Q_mean / A ** 2
    assert cycle_mean(0.0, "p") - p_out == pytest.approx(poiseuille, rel=0.1)
    assert cycle_mean(L, "Q") == pytest.approx(Q_mean, rel=1e-3)


# --------------------------------------------------------------------------- bad input

def _cca_file(tmp_path, edit, table=None):
    """``cca.yaml`` copied into ``tmp_path`` with ``edit(text)``, and its inlet table."""
    (tmp_path / "cca_inlet.dat").write_text(
        table if table is not None else (BOILEAU / "cca_inlet.dat").read_text())
    text = edit((BOILEAU / "cca.yaml").read_text())
    path = tmp_path / "cca.yaml"
    path.write_text(text)
    return path, text


def _line(text, needle):
    return next(i for i, s in enumerate(text.splitlines(), 1) if needle in s)


def _problems(path):
    with pytest.raises(ConfigError) as info:
        vesselnet.load_network(path)
    return info.value


def test_missing_inlet_file_names_network_file_line_and_node(tmp_path):
    path, text = _cca_file(tmp_path, lambda s: s.replace("file: cca_inlet.dat",
                                                         "file: no_such_inlet.dat"))
    err = _problems(path)
    (p,) = err.problems
    assert p.file == str(path) and p.line == _line(text, "n1:")
    assert p.path == "nodes.n1.flow.file"
    assert "no_such_inlet.dat" in p.message and "not found" in p.message
    assert f"{path}:{p.line}: nodes.n1.flow.file" in str(err)


def test_inlet_table_with_non_increasing_times(tmp_path):
    rows = (BOILEAU / "cca_inlet.dat").read_text().splitlines()
    rows[5], rows[6] = rows[6], rows[5]  # times of data lines 6 and 7 swapped
    path, _ = _cca_file(tmp_path, lambda s: s, table="\n".join(rows) + "\n")
    (p,) = _problems(path).problems
    table = tmp_path / "cca_inlet.dat"
    assert p.file == str(table) and p.line == 7
    assert p.path == "nodes.n1.flow.file"
    assert "increasing" in p.message and str(table) in p.message


@pytest.mark.parametrize("key, value", [("R1", "0.0"), ("C", "-1.7529e-10"), ("R2", "-1.0")])
def test_windkessel_parameters_must_be_positive(tmp_path, key, value):
    old = {"R1": "R1: 248750000.0", "C": "C: 1.7529e-10", "R2": "R2: 1869700000.0"}[key]
    path, text = _cca_file(tmp_path, lambda s: s.replace(old, f"{key}: {value}"))
    err = _problems(path)
    (p,) = err.problems
    assert p.file == str(path) and p.line == _line(text, "n2:")
    assert p.path == f"nodes.n2.{key}" and "must be > 0" in p.message
    assert f"{path}:{p.line}: nodes.n2.{key}" in str(err)


@pytest.mark.parametrize("R", ["0", "-3.0e8"])
def test_resistance_must_be_positive(tmp_path, R):
    path, text = _cca_file(tmp_path, lambda s: s.replace(
        "n2: {type: windkessel, R1: 248750000.0, C: 1.7529e-10, R2: 1869700000.0, p_out: 0.0}",
        f"n2: {{type: resistance, R: {R}}}"))
    (p,) = _problems(path).problems
    assert p.file == str(path) and p.line == _line(text, "n2:")
    assert p.path == "nodes.n2.R" and "must be > 0" in p.message


def test_all_bad_inputs_of_one_file_are_reported_together(tmp_path):
    def edit(s):
        s = s.replace("file: cca_inlet.dat", "file: missing.dat")
        return s.replace("C: 1.7529e-10", "C: 0")
    path, text = _cca_file(tmp_path, edit)
    found = {(p.path, p.line) for p in _problems(path).problems}
    assert found == {("nodes.n1.flow.file", _line(text, "n1:")),
                     ("nodes.n2.C", _line(text, "n2:"))}
