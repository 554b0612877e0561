"""Tests of loading and validating network descriptions."""

import copy
from pathlib import Path

import pytest

from vesselnet.errors import ConfigError
from vesselnet.io import Document, load_document, network_ends
from vesselnet.nodes import EndInfo, NodeCondition
from vesselnet.nodes import base as nodes_base
from vesselnet.nodes.catheter_tip import CatheterTip
from vesselnet.params import Param
from vesselnet.units import label, to_mmHg, unit_system

INSERTION = """\
name: insertion
description: aspiration catheter inserted into a straight artery
units: cgs
blood:
  density: 1.06
  viscosity: 0.035
initial:
  pressure: 1e4
vessels:
  - name: proximal
    from: inlet
    to: tip
    length: 10
    radius: 0.5
    wall: {young_modulus: 3e6, thickness: 0.05}
    cells: 200
    catheter: {radius: 0.2}
  - name: distal
    from: tip
    to: outlet
    length: 10.0
    radius: {proximal: 0.5, distal: 0.45}
    wall: {beta: 1.0e5}
    cells: 200
    initial: {velocity: 1.0}
    friction: {profile: 9}
nodes:
  inlet: {type: neumann}
  tip: {type: catheter-tip}
  outlet: {type: neumann}
run:
  t_end: 0.1
  save_at: [0.0, 0.05, 0.1]
  probes:
    - {vessel: distal, position: 5}
"""

# Every line marked "# <- key" carries a problem named key.
BROKEN = """\
name: broken
units: cgs
blod: {density: 1.06}                          # <- unknown-key
vessels:                                       # <- disconnected
  - name: proximal
    from: inlet
    to: tip
    length: 10.0
    radius: 0.5
    wall: {young_modulus: 3.0e6, thickness: 0.05}
    cells: 200
    catheter: {radius: 0.6}                    # <- catheter-too-wide
  - name: distal
    from: tip
    to: outlet
    length: true                               # <- bool-number
    radius: -0.5                               # <- negative-radius
    wall: {beta: 1e5}
    cells: 100
    cells: 200                                 # <- duplicate-key
  - name: lost                                 # <- missing-cells
    from: nowhere                              # <- undeclared-node
    to: island
    length: 1.0
    radius: 0.1
    wall: {beta: 1e5}
nodes:
  inlet: {type: neumann}
  tip: {type: catheter-tip}
  outlet: {type: neuman}                       # <- wrong-type
  island: {type: catheter-tip}                 # <- wrong-ends
  spare: {type: neumann}                       # <- unused-node
"""


def line_of(text, key):
    for number, line in enumerate(text.splitlines(), start=1):
        if line.rstrip().endswith(f"# <- {key}"):
            return number
    raise KeyError(key)


def write(tmp_path, text, name="net.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def problems_of(source):
    with pytest.raises(ConfigError) as info:
        load_document(source)
    return info.value.problems


def mapping():
    """The insertion network as a Python mapping."""
    return {
        "name": "insertion", "units": "cgs", "blood": {"density": 1.06},
        "vessels": [
            {"name": "proximal", "from": "inlet", "to": "tip", "length": 10, "radius": 0.5,
             "wall": {"beta": 1e5}, "cells": 20, "catheter": {"radius": 0.2}},
            {"name": "distal", "from": "tip", "to": "outlet", "length": 10, "radius": 0.5,
             "wall": {"beta": 1e5}, "cells": 20},
        ],
        "nodes": {"inlet": {"type": "neumann"}, "tip": {"type": "catheter-tip"},
                  "outlet": {"type": "neumann"}},
    }


# --------------------------------------------------------------------------- valid input

def test_valid_file_loads_and_is_normalised(tmp_path):
    path = write(tmp_path, INSERTION)
    doc = load_document(path)
    assert isinstance(doc, Document)
    assert doc.file == str(path) and doc.base_dir == tmp_path
    d = doc.data
    assert list(d) == ["name", "description", "units", "blood", "vessels", "nodes", "initial",
                       "solver", "run", "catheters", "friction", "plugins"]
    assert d["catheters"] == []
    assert d["blood"] == {"density": 1.06, "viscosity": 0.035}
    assert d["initial"] == {"pressure": 1e4, "velocity": 0.0}
    prox, dist = d["vessels"]
    assert prox["radius"] == {"proximal": 0.5, "distal": 0.5}
    assert prox["wall"] == {"young_modulus": 3e6, "thickness": 0.05}
    assert prox["catheter"] == {"radius": 0.2, "velocity": 0.0}
    assert prox["initial"] == {"pressure": 1e4, "velocity": 0.0}
    # viscosity > 0: the vessel without friction: takes the network default, profile 9
    assert d["friction"] == {"profile": 9.0}
    assert prox["friction"] == {"profile": 9.0} and prox["reference_pressure"] == 0.0
    assert isinstance(prox["length"], float) and isinstance(prox["cells"], int)
    assert dist["radius"] == {"proximal": 0.5, "distal": 0.45}
    assert dist["wall"] == {"beta": 1e5}
    assert dist["catheter"] is None
    assert dist["initial"] == {"pressure": 1e4, "velocity": 1.0}
    assert dist["friction"] == {"profile": 9.0}
    assert d["nodes"] == {"inlet": {"type": "neumann", "params": {}},
                          "tip": {"type": "catheter-tip", "params": dict.fromkeys(
                              CatheterTip.parameters)},  # no suction: every device None
                          "outlet": {"type": "neumann", "params": {}}}
    assert d["solver"] == {"order": 1, "cfl": 0.9, "limiter": "minmod", "stepping": None,
                           "relaxation": "global"}
    assert d["run"] == {"t_end": 0.1, "save_at": [0.0, 0.05, 0.1],
                        "probes": [{"vessel": "distal", "position": 5.0}],
                        "probe_interval": None, "cycles": None, "period": None,
                        "until_periodic": None, "checkpoint_interval": None, "save": None}
    # lines, with fallback to the nearest located parent
    assert doc.line(("vessels", 1, "radius", "distal")) == 22
    assert doc.line("nodes.tip.type") == 29
    assert doc.line(("vessels", 0, "no-such-key")) == 10


def test_network_ends_in_arrange_order(tmp_path):
    doc = load_document(write(tmp_path, INSERTION.replace(
        "  - name: proximal\n    from: inlet\n    to: tip\n",
        "  - name: proximal\n    from: tip\n    to: inlet\n")))
    ends = network_ends(doc)
    # the catheter tip puts the catheterised vessel first, whatever the file order
    assert ends["tip"] == [EndInfo("proximal", +1, True), EndInfo("distal", +1, False)]
    assert ends["inlet"] == [EndInfo("proximal", -1, True)]
    assert ends["outlet"] == [EndInfo("distal", -1, False)]
    assert network_ends(doc.data) == ends


def test_mapping_input():
    doc = load_document(mapping())
    assert doc.file is None and doc.base_dir == Path.cwd()
    assert doc.line(("vessels", 0)) is None
    assert doc.data["vessels"][0]["catheter"] == {"radius": 0.2, "velocity": 0.0}
    assert doc.data["run"] == {"t_end": None, "save_at": [], "probes": [],
                               "probe_interval": None, "cycles": None, "period": None,
                               "until_periodic": None, "checkpoint_interval": None,
                               "save": None}
    assert load_document(doc) is doc


def test_mapping_problems_name_mapping_file():
    m = mapping()
    m["vessels"][1]["radius"] = 0
    (problem,) = problems_of(m)
    assert problem.file == "<mapping>" and problem.line is None
    assert problem.path == "vessels[1].radius"
    assert str(problem).startswith("<mapping>: vessels[1].radius: must be > 0")


def test_null_optional_sections_count_as_absent():
    m = mapping()
    m.update(solver=None, run=None, initial=None, description=None)
    m["vessels"][1].update(catheter=None, friction=None)
    d = load_document(m).data
    assert d["description"] == "" and d["vessels"][1]["catheter"] is None


def test_junction_parameters_default_and_checked():
    m = mapping()
    m["vessels"].append({"name": "side", "from": "tip", "to": "outlet2", "length": 1,
                         "radius": 0.3, "wall": {"beta": 1e5}, "cells": 5})
    m["nodes"]["tip"] = {"type": "junction"}
    m["nodes"]["outlet2"] = {"type": "neumann"}
    m["vessels"][0].pop("catheter")
    d = load_document(m).data
    assert d["nodes"]["tip"] == {"type": "junction",
                                 "params": {"pressure": "static", "closure": "bernoulli"}}
    m["nodes"]["tip"] = {"type": "junction", "closure": "energy", "pressur": "static"}
    problems = problems_of(m)
    by_path = {p.path: p for p in problems}
    assert set(by_path) == {"nodes.tip.closure", "nodes.tip.pressur"}
    assert "'bernoulli'" in by_path["nodes.tip.closure"].allowed
    assert "'mass'" in by_path["nodes.tip.closure"].allowed
    assert "did you mean 'pressure'?" in by_path["nodes.tip.pressur"].message
    assert "closure" in by_path["nodes.tip.pressur"].allowed


# --------------------------------------------------------------------------- all problems at once

def test_all_problems_reported_with_file_and_line(tmp_path):
    path = write(tmp_path, BROKEN, "broken.yaml")
    problems = problems_of(path)
    assert all(p.file == str(path) for p in problems)
    found = {(p.path, p.line) for p in problems}
    expected = {
        ("blod", line_of(BROKEN, "unknown-key")),
        ("blood", 1),  # missing at top level: located at the document start
        ("vessels", line_of(BROKEN, "disconnected")),
        ("vessels[0].catheter.radius", line_of(BROKEN, "catheter-too-wide")),
        ("vessels[1].length", line_of(BROKEN, "bool-number")),
        ("vessels[1].radius", line_of(BROKEN, "negative-radius")),
        ("vessels[1].cells", line_of(BROKEN, "duplicate-key")),
        ("vessels[2].cells", line_of(BROKEN, "missing-cells")),
        ("vessels[2].from", line_of(BROKEN, "undeclared-node")),
        ("nodes.outlet.type", line_of(BROKEN, "wrong-type")),
        ("nodes.island", line_of(BROKEN, "wrong-ends")),
        ("nodes.spare", line_of(BROKEN, "unused-node")),
    }
    assert found == expected
    # sorted by line
    assert [p.line for p in problems] == sorted(p.line for p in problems)

    msg = {p.path: p for p in problems}
    assert "did you mean 'blood'?" in msg["blod"].message
    assert "blood" in msg["blod"].allowed and "vessels" in msg["blod"].allowed
    assert "missing required key 'blood'" in msg["blood"].message
    assert "[proximal, distal]" in msg["vessels"].message and "[lost]" in msg["vessels"].message
    assert "< 0.5" in msg["vessels[0].catheter.radius"].allowed
    assert "True is not a number" in msg["vessels[1].length"].message
    assert "must be > 0" in msg["vessels[1].radius"].message
    assert "duplicate key 'cells'" in msg["vessels[1].cells"].message
    assert "missing required key 'cells'" in msg["vessels[2].cells"].message
    undeclared = msg["vessels[2].from"]
    assert "'lost'" in undeclared.message and "'nowhere'" in undeclared.message
    assert "inlet, tip, outlet, island, spare" in undeclared.allowed
    wrong_type = msg["nodes.outlet.type"]
    assert "did you mean 'neumann'?" in wrong_type.message
    assert all(t in wrong_type.allowed for t in ("catheter-tip", "junction", "neumann"))
    ends = msg["nodes.island"]
    assert "lost" in ends.message and "exactly 2 vessel ends" in ends.allowed
    assert "not connected to any vessel" in msg["nodes.spare"].message

    text = str(ConfigError(problems))
    assert f"{path}:{line_of(BROKEN, 'wrong-type')}: nodes.outlet.type: unknown node type" in text


def test_top_level_problems_and_allowed_values():
    problems = problems_of({"name": 3, "units": "imperial", "solver": {"order": 3, "cfl": 0},
                            "extra": 1})
    by_path = {p.path: p for p in problems}
    assert set(by_path) == {"name", "units", "solver.order", "solver.cfl", "extra", "blood",
                            "vessels", "nodes"}
    assert "'cgs', 'si'" in by_path["units"].allowed
    assert by_path["solver.order"].allowed == "1 or 2"
    assert "<= 1" in by_path["solver.cfl"].allowed
    assert "allowed keys:" in by_path["extra"].allowed


def test_vessel_field_problems():
    m = mapping()
    v0, v1 = m["vessels"]
    v0.update(cells=2.5, wall={"young_modulus": 1e6}, radius={"proximal": 0.5, "distl": 0.4},
              friction={"profile": -2}, initial={"pressure": "high"})
    v1.update(name="proximal", wall={"beta": 1, "thickness": 0.1}, catheter={"radius": -1})
    by_path = {p.path: p for p in problems_of(m)}
    assert set(by_path) == {
        "vessels[0].cells", "vessels[0].wall.thickness", "vessels[0].radius.distl",
        "vessels[0].radius.distal", "vessels[0].friction.profile",
        "vessels[0].initial.pressure", "vessels[1].name", "vessels[1].wall",
        "vessels[1].catheter.radius",
        # the tip then has two catheterised vessels
        "nodes.tip"}
    assert "not an integer" in by_path["vessels[0].cells"].message
    assert "young_modulus is given" in by_path["vessels[0].wall.thickness"].message
    assert "did you mean 'distal'?" in by_path["vessels[0].radius.distl"].message
    assert "> -2" in by_path["vessels[0].friction.profile"].allowed
    assert "already used by vessels[0]" in by_path["vessels[1].name"].message
    assert "either" in by_path["vessels[1].wall"].allowed
    assert "catheter" in by_path["nodes.tip"].message


def test_topology_self_loop_and_tip_without_catheter():
    m = mapping()
    m["vessels"][0].pop("catheter")
    m["vessels"].append({"name": "loop", "from": "outlet", "to": "outlet", "length": 1,
                         "radius": 0.1, "wall": {"beta": 1e5}, "cells": 3})
    by_path = {p.path: p for p in problems_of(m)}
    assert set(by_path) == {"vessels[2].to", "nodes.tip", "nodes.outlet"}
    assert "same node 'outlet'" in by_path["vessels[2].to"].message
    assert "0 of proximal, distal carry a catheter" in by_path["nodes.tip"].message
    assert "3 vessel ends" in by_path["nodes.outlet"].message


def test_run_problems():
    m = mapping()
    m["run"] = {"t_end": -1, "save_at": [0.1, 0.1, -0.2],
                "probes": [{"vessel": "distl", "position": 1}, {"vessel": "distal",
                                                                 "position": 11},
                           {"vessel": "distal"}]}
    by_path = {p.path: p for p in problems_of(m)}
    assert set(by_path) == {"run.t_end", "run.save_at[1]", "run.save_at[2]",
                            "run.probes[0].vessel", "run.probes[1].position",
                            "run.probes[2].position"}
    assert "must increase" in by_path["run.save_at[1]"].message
    assert "did you mean 'distal'?" in by_path["run.probes[0].vessel"].message
    assert "[0, 10]" in by_path["run.probes[1].position"].allowed


def test_empty_and_wrong_sections():
    by_path = {p.path: p for p in problems_of({"name": "x", "units": "si",
                                               "blood": {"density": True}, "vessels": [],
                                               "nodes": []})}
    assert set(by_path) == {"blood.density", "vessels", "nodes"}
    assert "at least one vessel" in by_path["vessels"].message
    with pytest.raises(TypeError):
        load_document([1, 2])


def test_document_must_be_a_mapping(tmp_path):
    (problem,) = problems_of(write(tmp_path, "- 1\n- 2\n"))
    assert problem.path == "" and problem.line == 1 and "must be a mapping" in problem.message
    (problem,) = problems_of(write(tmp_path, "# empty\n"))
    assert "must be a mapping" in problem.message


def test_duplicate_keys_merged_with_other_problems(tmp_path):
    text = INSERTION.replace("  density: 1.06\n", "  density: 1.06\n  density: 1.07\n")
    text = text.replace("cells: 200\n    initial", "cells: 0\n    initial")
    problems = problems_of(write(tmp_path, text))
    assert [(p.path, p.line) for p in problems] == [("blood.density", 6),
                                                    ("vessels[1].cells", 25)]


def test_unreadable_file(tmp_path):
    (problem,) = problems_of(tmp_path / "missing.yaml")
    assert problem.file == str(tmp_path / "missing.yaml")
    assert "cannot read" in problem.message


def test_yaml_syntax_error_located(tmp_path):
    (problem,) = problems_of(write(tmp_path, "name: x\nvessels: [1, 2\nnodes: {}\n"))
    assert problem.line is not None and "YAML syntax error" in problem.message


# --------------------------------------------------------------------------- signal parameters

class _Inflow(NodeCondition):
    """A test boundary with a signal parameter."""

    type_name = "test-inflow"
    parameters = {
        "flow": Param("signal", "inflow", unit="flow"),
        "gain": Param("number", "gain", default=1.0, minimum=0),
    }


@pytest.fixture
def inflow_type(monkeypatch):
    monkeypatch.setitem(nodes_base._BUILTIN, _Inflow.type_name, _Inflow)
    return _Inflow


def test_signal_parameters(tmp_path, inflow_type):
    (tmp_path / "q.csv").write_text("0 0\n1 10\n")
    text = INSERTION.replace("inlet: {type: neumann}",
                             "inlet: {type: test-inflow, flow: {file: q.csv, period: 1}}")
    doc = load_document(write(tmp_path, text))
    params = doc.data["nodes"]["inlet"]["params"]
    assert params["gain"] == 1.0
    assert params["flow"](0.5) == pytest.approx(5.0)


def test_signal_problems_merged_and_located(tmp_path, inflow_type):
    text = INSERTION.replace("inlet: {type: neumann}",
                             "inlet: {type: test-inflow, flow: {expression: 'sin(', gain: -1}}")
    text = text.replace("outlet: {type: neumann}", "outlet: {type: test-inflow}")
    path = write(tmp_path, text)
    problems = problems_of(path)
    paths = {p.path for p in problems}
    assert "nodes.outlet.flow" in paths  # missing required parameter
    flow = [p for p in problems if p.path.startswith("nodes.inlet.flow")]
    assert flow and all(p.file == str(path) and p.line == 28 for p in flow)


# --------------------------------------------------------------------------- units

def test_units():
    cgs, si = unit_system("cgs"), unit_system("si")
    assert cgs.name == "cgs" and label("pressure", "cgs") == "dyne/cm^2"
    assert label("velocity", si) == "m/s"
    assert cgs.factor("flow") == pytest.approx(1e-6)
    assert to_mmHg(133.322387415, "si") == pytest.approx(1.0)
    assert to_mmHg(1333.22387415, cgs) == pytest.approx(1.0)
    with pytest.raises(KeyError):
        unit_system("imperial")
    with pytest.raises(KeyError, match="did you mean 'pressure'"):
        cgs.label("presure")


def test_mapping_is_not_modified():
    m = mapping()
    before = copy.deepcopy(m)
    load_document(m)
    assert m == before


# --------------------------------------------------------------------------- friction default

def _friction_doc(viscosity, top=None, own=None):
    v = {"name": "a", "from": "in", "to": "out", "length": 10, "radius": 0.5,
         "wall": {"beta": 2e5}, "cells": 5}
    if own is not None:
        v["friction"] = own
    m = {"name": "f", "units": "cgs", "blood": {"density": 1.06, "viscosity": viscosity},
         "vessels": [v], "nodes": {"in": {"type": "neumann"}, "out": {"type": "neumann"}}}
    if top is not None:
        m["friction"] = top
    return load_document(m).data


def test_friction_applies_where_viscosity_is_given():
    assert _friction_doc(0.04)["vessels"][0]["friction"] == {"profile": 9.0}
    assert _friction_doc(0.04, own={"profile": 2})["vessels"][0]["friction"] == {"profile": 2.0}
    assert _friction_doc(0.04, top={"profile": 2})["vessels"][0]["friction"] == {"profile": 2.0}
    assert _friction_doc(0.04, top={})["vessels"][0]["friction"] == {"profile": 9.0}


def test_friction_none_and_inviscid():
    assert _friction_doc(0.04, own="none")["vessels"][0]["friction"] is None
    d = _friction_doc(0.04, top="none")
    assert d["friction"] is None and d["vessels"][0]["friction"] is None
    assert _friction_doc(0.04, top="none", own={"profile": 4})["vessels"][0]["friction"] == {
        "profile": 4.0}
    # inviscid blood: no friction unless a vessel asks (its K_R is 0 anyway)
    assert _friction_doc(0.0)["vessels"][0]["friction"] is None


def test_friction_bad_values_reported():
    for top, own, where in ((5, None, "friction"), ("off", None, "friction"),
                            ({"profile": -3}, None, "friction.profile"),
                            (None, "off", "vessels[0].friction"),
                            ({"zeta": 2}, None, "friction.zeta")):
        with pytest.raises(ConfigError) as exc:
            _friction_doc(0.04, top=top, own=own)
        assert [p.path for p in exc.value.problems] == [where], (top, own)


def test_default_friction_reaches_the_cells():
    import numpy as np

    from vesselnet.layout import Layout
    from vesselnet.network import load_network

    doc = {"name": "f", "units": "cgs", "blood": {"density": 1.0, "viscosity": 0.04},
           "vessels": [{"name": "a", "from": "in", "to": "out", "length": 10, "radius": 0.5,
                        "wall": {"beta": 2e5}, "cells": 4}],
           "nodes": {"in": {"type": "neumann"}, "out": {"type": "neumann"}}}
    lay = Layout(load_network(doc))
    assert np.allclose(lay.K_R, 2 * (9 + 2) * np.pi * 0.04 / 1.0)


def test_default_friction_changes_no_shipped_network():
    # every shipped network either is inviscid or gives each vessel its own friction:, so the
    # network default (profile 9) changes none of their results; if one relied on the default,
    # docs/network-format.md ("friction") would have to say so
    import numpy as np

    from vesselnet.io.strict_yaml import load_located
    from vesselnet.layout import Layout
    from vesselnet.network import load_network

    # (the one network written for the default: the balloon-guide sketch of this round)
    uses_default = {"networks/catheters/balloon-guide.yaml"}
    root = Path(__file__).resolve().parents[1]
    changed = set()
    for path in sorted((root / "networks").rglob("*.yaml")):
        raw, _ = load_located(path.read_text(encoding="utf-8"), str(path))
        new = Layout(load_network(load_document(raw, base_dir=path.parent)))
        old = Layout(load_network(load_document({**raw, "friction": "none"},
                                                base_dir=path.parent)))
        if not np.array_equal(new.K_R, old.K_R):
            changed.add(path.relative_to(root).as_posix())
    assert changed == uses_default
