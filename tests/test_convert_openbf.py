"""Tests of the openBF converter (vesselnet.convert.openbf) and of the networks made with it.

The openBF models come from the repository's ``reference-data/`` (or
``$VESSELNET_REFERENCE_DATA``), shipped with their origin and licence notices.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

import vesselnet
import vesselnet.signals
from vesselnet.convert.openbf import (SHIPPED_NETWORKS, characteristic_impedance, convert_file,
                                      convert_mapping, converged_cycles, detect_version,
                                      dump_network, read_model, regenerate_shipped,
                                      wall_thickness)
from vesselnet.errors import ConfigError
from vesselnet.io.strict_yaml import load_located

REPO = Path(__file__).resolve().parents[1]
NETWORKS = REPO / "networks"
REF = Path(os.environ.get("VESSELNET_REFERENCE_DATA") or REPO / "reference-data")


MODELS = {
    "single-artery": "openbf-results-single-artery/single-artery.yml",
    "bifurcation": "openbf-results-bifurcation/bifurcation.yml",
    "conjunction": "openbf-results-conjunction/conjunction.yml",
    "aspirator": "openbf-results-aspirator/aspirator.yml",
    "adan56-1x": "openbf-results-adan56/adan56.yml",
    "cca": "boileau2015-common-carotid/cca.yaml",
    "uta": "boileau2015-upper-thoracic-aorta/uta.yaml",
    "ibif": "boileau2015-aortic-bifurcation/ibif.yaml",
    "adan56-2x": "boileau2015-adan56/adan56.yaml",
    "circle-of-willis": "alastruey2007-circle-of-willis/circle_of_willis.yaml",
    "matthys": "matthys2007-37-artery-invitro/invitro_model.yaml",
}


def convert(key, **options):
    path = REF / MODELS[key]
    data, _ = read_model(path)
    return convert_mapping(data, source_dir=path.parent, **options)


def vessel(net, name):
    return next(v for v in net["vessels"] if v["name"] == name)


def node_of_end(net, name, end="to"):
    return net["nodes"][vessel(net, name)[end]]


def beta_openbf(E, h, R):
    """vesselnet beta of openBF's tube law, (4/3) sqrt(pi) E h / A0."""
    return 4.0 / 3.0 * math.sqrt(math.pi) * E * h / (math.pi * R * R)


def tiny_model(**vessel_keys):
    """A one-vessel openBF 1.x model; its inlet table is written by the ``inlet`` fixture."""
    v = {"label": "a", "sn": 1, "tn": 2, "L": 0.1, "R0": 0.01, "E": 4e5, "h0": 1e-3,
         "inlet": "Q", "inlet file": "q.dat", "inlet number": 1, "outlet": "reflection",
         "Rt": 0.0}
    v.update(vessel_keys)
    v = {k: x for k, x in v.items() if x is not None}
    return {"project name": "tiny", "blood": {"rho": 1060.0, "mu": 0.004},
            "solver": {"Ccfl": 0.9, "cycles": 2, "jump": 5, "convergence tolerance": 1.0},
            "network": [v]}


@pytest.fixture
def inlet(tmp_path):
    (tmp_path / "q.dat").write_text("0.0 1e-6\n0.4 5e-6\n0.8 1e-6\n")
    return tmp_path


# --------------------------------------------------------------------------- every model

@pytest.mark.parametrize("key", sorted(MODELS))
def test_every_reference_model_converts(key, tmp_path):
    out = convert_file(REF / MODELS[key], tmp_path / "net.yaml")
    data, _ = load_located(out.read_text(), str(out))
    assert data["units"] == "si"
    assert len(data["vessels"]) == len(read_model(REF / MODELS[key])[0]["network"])
    for spec in data["nodes"].values():
        sig = spec.get("flow") or (spec.get("pressure") if spec["type"] == "pressure" else None)
        if isinstance(sig, dict):
            assert (tmp_path / sig["file"]).is_file()  # copied beside, relative path
            s = vesselnet.signals.parse_signal(sig, base_dir=tmp_path)
            assert s(0.0) == pytest.approx(s(sig["period"]))


# --------------------------------------------------------------------------- tube law

def test_beta_factor_four_thirds():
    net = convert("single-artery")
    v = vessel(net, "A1")
    assert v["radius"] == 9.87e-3
    # README: vesselnet beta_v = (4/3) sqrt(pi) E h0 / A0 = 2.53281e6 Pa/m
    assert v["wall"]["beta"] == pytest.approx(beta_openbf(400e3, 0.82e-3, 9.87e-3), rel=1e-12)
    assert v["wall"]["beta"] == pytest.approx(2.53281e6, rel=1e-5)
    # 4/3 times vesselnet's own E h0 sqrt(pi) / A0
    own = vesselnet.model.beta_from_wall(400e3, 0.82e-3, math.pi * 9.87e-3**2)
    assert v["wall"]["beta"] / own == pytest.approx(4 / 3, rel=1e-12)


def test_wall_law_when_h0_is_absent():
    net = convert("bifurcation")
    # README: parent h0 = 0.9687 mm from the law, beta_v = 6.33706e6; daughters 1.36161e7
    assert wall_thickness(0.758242250e-2) == pytest.approx(0.9687e-3, abs=5e-8)
    assert vessel(net, "P")["wall"]["beta"] == pytest.approx(6.33706e6, rel=1e-5)
    assert vessel(net, "d1")["wall"]["beta"] == pytest.approx(1.36161e7, rel=1e-5)


def test_taper_keeps_openbf_beta_per_cell():
    net = convert("matthys")
    v = vessel(net, "v1")  # Rp 14.4 mm -> Rd 13 mm, E 683224.72873, no h0 (law at Rp in 2.x)
    assert v["radius"] == {"proximal": 0.0144, "distal": 0.013}
    E, h = 683224.72873, wall_thickness(0.0144)
    assert v["wall"] == {"young_modulus": pytest.approx(E * 4 / 3), "thickness": h}
    doc = vesselnet.network.Vessel(name="v1", source="a", target="b", length=v["length"],
                                   radius=(0.0144, 0.013), wall=v["wall"], cells=v["cells"])
    R = 0.0144 + (0.013 - 0.0144) * doc.cell_centres() / doc.length
    np.testing.assert_allclose(doc.stiffness(), beta_openbf(E, h, R), rtol=1e-12)


def test_taper_1x_uses_mean_radius_for_the_wall_law(inlet):
    net = convert_mapping(tiny_model(R0=None, h0=None, Rp=0.012, Rd=0.008), source_dir=inlet)
    v = net["vessels"][0]
    assert v["radius"] == {"proximal": 0.012, "distal": 0.008}
    assert v["wall"]["thickness"] == wall_thickness(0.010)
    assert v["wall"]["young_modulus"] == 4e5 / 0.75


def test_strict_2x_taper_is_uniform(inlet):
    model = tiny_model(R0=None, Rp=0.012, Rd=0.008)
    net = convert_mapping(model, source_dir=inlet, version="2", strict_openbf=True)
    assert net["vessels"][0]["radius"] == 0.012


def test_reference_pressure_and_initial_state():
    net = convert("adan56-2x")
    assert net["initial"] == {"pressure": 10000.0, "velocity": 0.0}
    assert all(v["reference_pressure"] == 10000.0 for v in net["vessels"])
    # M = max(5, M, ceil(1000 L)); README: 8933 cells in all, with or without M
    assert sum(v["cells"] for v in net["vessels"]) == 8933
    assert sum(v["cells"] for v in convert("adan56-1x")["vessels"]) == 8933
    assert vessel(net, "aortic_arch_I")["cells"] == 75  # M = 74 < ceil(74.41)


# --------------------------------------------------------------------------- friction

def test_friction_profile_defaults(inlet):
    assert convert_mapping(tiny_model(), source_dir=inlet)["vessels"][0]["friction"] == {
        "profile": 9.0}
    assert convert_mapping(tiny_model(), source_dir=inlet, version="2")["vessels"][0][
        "friction"] == {"profile": 2.0}
    assert convert_mapping(tiny_model(gamma_profile=4), source_dir=inlet)["vessels"][0][
        "friction"] == {"profile": 4.0}


def test_misspelt_gamma_key(inlet):
    model = tiny_model(**{"gamma profile": 5})
    net = convert_mapping(model, source_dir=inlet, version="2")
    assert net["vessels"][0]["friction"] == {"profile": 5.0}
    assert "gamma profile" in net["description"]
    strict = convert_mapping(model, source_dir=inlet, version="2", strict_openbf=True)
    assert strict["vessels"][0]["friction"] == {"profile": 2.0}  # openBF ignores the key


def test_friction_in_reference_models():
    assert vessel(convert("single-artery"), "A1")["friction"] == {"profile": 9.0}  # 1.x default
    assert vessel(convert("cca"), "common_carotid_artery")["friction"] == {"profile": 2.0}
    assert vessel(convert("circle-of-willis"), "1-Ascendingaorta")["friction"] == {
        "profile": 9.0}  # 'gamma profile: 9'


# --------------------------------------------------------------------------- outlets

def _z0(E, h, R, rho=1060.0):
    return characteristic_impedance(beta_openbf(E, h, R), R, rho)


def test_windkessel_without_r2_splits_total_resistance(inlet):
    model = tiny_model(outlet="wk3", Rt=None, R1=1e9, Cc=1e-9)
    z0 = _z0(4e5, 1e-3, 0.01)
    node = convert_mapping(model, source_dir=inlet)["nodes"]["n2"]
    assert node["type"] == "windkessel"
    assert node["R1"] == pytest.approx(z0) and node["R1"] + node["R2"] == pytest.approx(1e9)
    with pytest.raises(ConfigError, match="needs 'R2' in openBF 1.x"):
        convert_mapping(model, source_dir=inlet, strict_openbf=True)
    strict2 = convert_mapping(model, source_dir=inlet, version="2", strict_openbf=True)
    assert strict2["nodes"]["n2"]["R1"] == 1e9  # openBF 2.x keeps R1, R2 = R1 - Z0
    assert strict2["nodes"]["n2"]["R2"] == pytest.approx(1e9 - z0)


def test_windkessel_r1_default_is_characteristic_impedance(inlet):
    net = convert_mapping(tiny_model(outlet="wk3", Rt=None, R2=1e9, Cc=1e-9), source_dir=inlet)
    node = net["nodes"]["n2"]
    assert node["R1"] == pytest.approx(_z0(4e5, 1e-3, 0.01), rel=1e-12)
    assert node["R2"] == 1e9 and node["C"] == 1e-9 and node["p_out"] == 0.0


def test_wk2_and_pout(inlet):
    node = convert_mapping(tiny_model(outlet="wk2", Rt=None, R1=1e9, Cc=1e-9, Pout=500.0),
                           source_dir=inlet)["nodes"]["n2"]
    assert node["R1"] == pytest.approx(_z0(4e5, 1e-3, 0.01)) and node["R1"] + node["R2"] == \
        pytest.approx(1e9)
    assert node["p_out"] == 500.0


def test_reflection_outlet(inlet):
    assert convert_mapping(tiny_model(Rt=0.3), source_dir=inlet)["nodes"]["n2"] == {
        "type": "reflection", "coefficient": 0.3}
    # 2.x: no R1 -> reflection with Rt default 0
    net = convert_mapping(tiny_model(outlet=None, Rt=None), source_dir=inlet, version="2")
    assert net["nodes"]["n2"] == {"type": "reflection", "coefficient": 0.0}


def test_windkessels_of_reference_models():
    node = node_of_end(convert("single-artery"), "A1")
    assert node == {"type": "windkessel", "R1": 1.17e7, "C": 1.0163e-8, "R2": 1.12e8,
                    "p_out": 0.0}
    # Circle of Willis: R1 of the file is the total resistance (no R2): R1 = Z0, R2 = R - Z0
    cow = convert("circle-of-willis")
    node = node_of_end(cow, "8-Thoracicaorta")
    assert node["R1"] + node["R2"] == pytest.approx(1.8e8)
    assert node["R1"] == pytest.approx(_z0(4e5, wall_thickness(0.00999), 0.00999), rel=1e-12)
    # Matthys: placeholder Cc = 1e-13 -> pure resistance R_T
    node = node_of_end(convert("matthys"), "v3")
    assert node == {"type": "resistance", "R": pytest.approx(2.67e9), "p_out": 0.0}


def test_cca_paper_values_match_the_windkessel():
    net = vesselnet.load_network(NETWORKS / "boileau2015" / "cca.yaml")
    v = net.vessels[0]
    assert v.radius == (3.0e-3, 3.0e-3) and v.reference_pressure == 10900.0
    assert v.initial["pressure"] == 10900.0
    beta = v.stiffness()[0]
    assert beta == pytest.approx(1.755256e7, rel=1e-6)  # README value
    # Z0 at the diastolic area equals the paper's R1 (README consistency check)
    assert characteristic_impedance(beta, 3.0e-3, 1060.0) == pytest.approx(
        net.nodes["n2"].params["R1"], rel=1e-4)


# --------------------------------------------------------------------------- nodes

def test_junction_pressure_flavours():
    assert node_of_end(convert("conjunction"), "P") == {"type": "junction", "pressure": "total"}
    assert node_of_end(convert("bifurcation"), "P") == {"type": "junction", "pressure": "static"}
    adan = convert("adan56-1x")
    kinds = [n.get("pressure") for n in adan["nodes"].values() if n["type"] == "junction"]
    assert kinds.count("total") == 16 and kinds.count("static") == 30  # README


def test_aspirator_has_two_inlets(tmp_path):
    out = convert_file(REF / MODELS["aspirator"], tmp_path / "asp.yaml")
    net, _ = load_located(out.read_text(), str(out))
    n1, n3 = net["nodes"]["n1"], net["nodes"]["n3"]
    assert n1 == {"type": "inflow", "flow": {"file": "aspirator_inlet.dat", "period": 1.1}}
    assert n3 == {"type": "inflow", "flow": {"file": "aspirator_2_inlet.dat", "period": 1.0}}
    assert net["nodes"]["n2"] == {"type": "junction", "pressure": "static"}  # 2 in, 1 out
    assert net["run"]["t_end"] == pytest.approx(100 * 1.1)  # period of the first inlet
    for name in ("aspirator_inlet.dat", "aspirator_2_inlet.dat"):
        assert (tmp_path / name).read_bytes() == \
            (REF / "openbf-results-aspirator" / name).read_bytes()


def test_run_section(inlet):
    net = convert_mapping(tiny_model(), source_dir=inlet)
    assert net["run"] == {"cycles": 2, "period": 0.8, "t_end": 1.6,
                          "save_at": [0.8, 1.0, 1.2, 1.4, 1.6]}
    assert net["solver"] == {"order": 1, "cfl": 0.9}
    assert convert_mapping(tiny_model(), source_dir=inlet, cycles=5)["run"]["t_end"] == 4.0


# --------------------------------------------------------------------------- inlet tables

def test_inlet_table_copied_and_converted(tmp_path):
    src = tmp_path / "model"
    src.mkdir()
    (src / "tables").mkdir()
    # three columns and a time that steps back: rewritten as two increasing columns
    (src / "tables" / "q.dat").write_text("0.0 1e-6 7\n0.4 5e-6 7\n0.39 4e-6 7\n0.8 1e-6 7\n")
    model = tiny_model(**{"inlet file": "tables/q.dat"})
    (src / "m.yml").write_text(dump_network(model))
    out = convert_file(src / "m.yml", tmp_path / "out" / "net.yaml")
    net, _ = load_located(out.read_text(), str(out))
    assert net["nodes"]["n1"]["flow"] == {"file": "q.dat", "period": 0.8}
    table = (tmp_path / "out" / "q.dat").read_text().splitlines()
    assert table[0].startswith("#") and table[1:] == ["0.0 1e-06", "0.4 5e-06", "0.8 1e-06"]
    assert "dropped data rows 3" in net["description"]
    assert out.read_text().startswith("# Converted by vesselnet.convert.openbf from the openBF "
                                      "model m.yml.")


def test_missing_inlet_table_is_reported(tmp_path):
    with pytest.raises(ConfigError, match="inlet table 'q.dat' of vessel 'a' not found"):
        convert_mapping(tiny_model(), source_dir=tmp_path)


# --------------------------------------------------------------------------- problems

def test_unknown_keys_are_listed(tmp_path, inlet):
    model = tiny_model(colour="red", Rpx=0.01)
    model["extra"] = 1
    model["solver"]["speed"] = 2
    (inlet / "m.yml").write_text(dump_network(model))
    with pytest.raises(ConfigError) as err:
        convert_file(inlet / "m.yml", tmp_path / "out.yaml")
    text = str(err.value)
    for key in ("'colour'", "'Rpx'", "'extra'", "'speed'"):
        assert f"unknown openBF key {key}" in text
    assert "(did you mean 'Rp'?)" in text
    assert all(p.line is not None for p in err.value.problems)
    assert isinstance(err.value, ValueError)
    # the caller may skip keys knowingly
    convert_mapping(tiny_model(colour="red"), source_dir=inlet, ignore_keys=["colour"])


def test_unsupported_and_invalid_values(inlet):
    with pytest.raises(ConfigError) as err:
        convert_mapping(tiny_model(phi=0.5, L=-1.0, outlet="wk4"), source_dir=inlet)
    text = str(err.value)
    assert "phi: 0.5 is not supported" in text and "L must be > 0" in text
    with pytest.raises(ConfigError, match="without an 'outlet'"):
        convert_mapping(tiny_model(outlet=None), source_dir=inlet)
    with pytest.raises(ConfigError, match="needs 'Cc' > 0"):
        convert_mapping(tiny_model(outlet="wk3", R1=1e9, R2=1e9), source_dir=inlet)


def test_charlton_metadata_section_needs_ignoring():
    path = REF / "charlton2019-pwdb-116-artery" / "config.yml"
    data, _ = read_model(path)
    with pytest.raises(ConfigError, match="unknown openBF key 'Heart function'"):
        convert_mapping(data, source_dir=path.parent)
    net = convert_mapping(data, source_dir=path.parent, ignore_keys=["Heart function"])
    assert len(net["vessels"]) == 116
    assert net["solver"]["cfl"] == 0.75
    wk = [n for n in net["nodes"].values() if n["type"] == "windkessel"]
    assert len(wk) == 46 and all(n["p_out"] == pytest.approx(4426.2904) for n in wk)


def test_detect_version():
    assert detect_version({"project name": "x"}) == "1"
    assert detect_version({"project_name": "x"}) == "2"
    assert detect_version({"solver": {"convergence tolerance": 1}}) == "1"
    assert detect_version({"network": [{"inlet file": "a"}]}) == "1"


def test_dump_round_trip(inlet):
    net = convert_mapping(tiny_model(R0=None, Rp=0.012, Rd=0.008, Pext=1e4), source_dir=inlet)
    back, _ = load_located(dump_network(net), "x.yaml")
    assert back == net
    import yaml

    assert yaml.safe_load(dump_network(net)) == net  # plain PyYAML reads the floats too


# --------------------------------------------------------------------------- shipped networks

SHIPPED = [item.out for item in SHIPPED_NETWORKS]


def test_shipped_networks_are_fresh_conversions(tmp_path):
    regenerate_shipped(REF, tmp_path)
    made = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    assert {str(p) for p in made if p.suffix == ".yaml"} == set(SHIPPED)
    stale = [str(p) for p in made if (tmp_path / p).read_bytes() != (NETWORKS / p).read_bytes()]
    assert not stale, ("shipped files differ from a fresh conversion; run "
                       "'python -m vesselnet.convert.openbf --regenerate': " + ", ".join(stale))


def test_converged_cycles(tmp_path):
    f = tmp_path / "x.conv"
    f.write_text("Converged after 2 iterations\n")
    assert converged_cycles(f) == 3  # the first comparison ends cycle 2
    f.write_text("Not converged after 100 cycles\n")
    assert converged_cycles(f) == 100
    f.write_text("something else\n")
    with pytest.raises(ValueError, match="not an openBF .conv"):
        converged_cycles(f)


@pytest.mark.parametrize("case, cycles", [("single-artery", 12), ("bifurcation", 13),
                                          ("conjunction", 3), ("aspirator", 3), ("adan56", 16)])
def test_shipped_openbf_networks_run_as_many_cycles_as_openbf(case, cycles):
    """t_end = the cycles of openBF's .conv (not its cap of 100); save_at = its last cycle."""
    item = next(i for i in SHIPPED_NETWORKS if i.out == f"openbf/{case}.yaml")
    assert converged_cycles(REF / item.conv) == cycles
    data, _ = load_located((NETWORKS / item.out).read_text(), item.out)
    T = data["nodes"]["n1"]["flow"]["period"]
    assert data["run"]["t_end"] == pytest.approx(cycles * T)
    assert data["run"]["save_at"][0] == pytest.approx((cycles - 1) * T)
    ref = np.loadtxt(REF / f"openbf-results-{case}" / f"{data['vessels'][0]['name']}_P.last")
    assert (cycles - 1) * T <= ref[0, 0] < ref[-1, 0] <= cycles * T + 1e-3  # openBF's last cycle


def _missing_types(path):
    data, _ = load_located(Path(path).read_text(), str(path))
    types = vesselnet.node_types()
    missing = sorted({n["type"] for n in data["nodes"].values() if n["type"] not in types})
    junction = types.get("junction")
    if junction is not None and any(n.get("pressure") == "total" for n in data["nodes"].values()):
        if "total" not in junction.parameters["pressure"].choices:
            missing.append("junction pressure: total")
    return missing


@pytest.mark.parametrize("out", SHIPPED)
def test_shipped_network_loads(out):
    path = NETWORKS / out
    missing = _missing_types(path)
    if missing:
        pytest.skip(f"node types not registered yet: {', '.join(missing)}")
    net = vesselnet.load_network(path)
    assert net.units == "si" and net.run["t_end"] > 0
    assert len(net.run["save_at"]) >= 2 or net.run["until_periodic"] is not None
    for v in net.vessels:
        assert np.all(v.stiffness() > 0)


@pytest.mark.parametrize("out", ["openbf/single-artery.yaml", "openbf/conjunction.yaml",
                                 "openbf/aspirator.yaml", "matthys2007/invitro_37.yaml"])
def test_shipped_network_runs_a_few_steps(out):
    path = NETWORKS / out
    missing = _missing_types(path)
    if missing:
        pytest.skip(f"node types not registered yet: {', '.join(missing)}")
    net = vesselnet.load_network(path)
    res = vesselnet.simulate(net, t_end=0.02, save_at=[])
    for v in net.vessels:
        p = res.field(v.name, "p")
        assert np.all(np.isfinite(p))


@pytest.mark.parametrize("case, cycles, vessels", [("single-artery", 12, ["A1"]),
                                                   ("conjunction", 4, ["P", "d1"])])
def test_converted_network_matches_openbf(case, cycles, vessels):
    """vesselnet's last cycle of a converted case vs openBF's own result, at mid-vessel."""
    missing = _missing_types(NETWORKS / "openbf" / f"{case}.yaml")
    if missing:
        pytest.skip(f"node types not registered yet: {', '.join(missing)}")
    net = vesselnet.load_network(NETWORKS / "openbf" / f"{case}.yaml")
    T = net.nodes["n1"].params["flow"].period
    start = (cycles - 1) * T
    res = vesselnet.simulate(net, t_end=cycles * T, save_at=list(start + np.linspace(0, T, 100)))
    times = np.asarray(res.times)
    last = times >= start - 1e-9
    for name in vessels:
        ref = np.loadtxt(REF / f"openbf-results-{case}" / f"{name}_P.last")
        mid = net.vessel(name).cells // 2 - 1  # openBF's column 4: cell floor(M/2), 1-based
        p = np.interp(ref[:, 0] % T, times[last] - start, res.field(name, "p")[last][:, mid])
        pulse = np.ptp(ref[:, 3])
        assert np.max(np.abs(p - ref[:, 3])) < 0.015 * pulse


# --------------------------------------------------------------------------- names, positions, run

def test_vessel_names_positions_and_run_options(inlet):
    model = tiny_model(label="a seg_0")
    plain = convert_mapping(model, source_dir=inlet)
    assert plain["vessels"][0]["name"] == "a seg_0"
    net = convert_mapping(model, source_dir=inlet, vessel_names={"a seg_0": "artery"},
                          node_positions={"n1": [0, 0.5], "n2": (0.1, 0.5)},
                          run_options={"probe_interval": 1e-3, "save_at": []})
    assert net["vessels"][0]["name"] == "artery"
    assert net["nodes"]["n1"]["position"] == [0.0, 0.5]
    assert net["nodes"]["n2"]["position"] == [0.1, 0.5]
    assert net["run"]["probe_interval"] == 1e-3 and net["run"]["save_at"] == []
    assert "save_at = the last cycle" not in net["description"]
    called = convert_mapping(model, source_dir=inlet, vessel_names=lambda s: s.upper())
    assert called["vessels"][0]["name"] == "A SEG_0"
    with pytest.raises(ValueError, match="node_positions names nodes the model does not have: n9"):
        convert_mapping(model, source_dir=inlet, node_positions={"n9": [0, 0]})


def test_vessel_names_must_stay_unique(inlet):
    model = tiny_model()
    b = {k: x for k, x in model["network"][0].items() if not k.startswith("inlet")}
    model["network"].append({**b, "label": "b", "sn": 2, "tn": 3})
    del model["network"][0]["outlet"], model["network"][0]["Rt"]
    with pytest.raises(ValueError, match="the same name: x"):
        convert_mapping(model, source_dir=inlet, vessel_names=lambda s: "x")


def test_read_positions_rejects_bad_rows(tmp_path):
    from vesselnet.convert.openbf import read_positions

    f = tmp_path / "p.csv"
    for text, message in [("x,y\nn1,0,0\n", "header"), ("node,x,y\nn1,0\n", "not a row"),
                          ("node,x,y\nn1,0,nan\n", "finite"),
                          ("node,x,y\nn1,0,0\nn1,1,1\n", "listed twice")]:
        f.write_text(text)
        with pytest.raises(ValueError, match=message):
            read_positions(f)


@pytest.mark.parametrize("out", ["charlton2019/pwdb-116.yaml",
                                 "alastruey2007/circle_of_willis.yaml"])
def test_circle_of_willis_networks_have_every_node_placed(out):
    net = vesselnet.load_network(NETWORKS / out)
    assert all(n.position is not None for n in net.nodes.values())
    xs = [n.position[0] for n in net.nodes.values()]
    assert min(xs) < 0 < max(xs)      # both sides of the body



def test_module_entry_point_converts_a_model(tmp_path):
    # `python -m vesselnet.convert.openbf MODEL -o OUT` (the package's __main__)
    import subprocess
    import sys

    (tmp_path / "q.dat").write_text("0.0 1e-6\n0.5 2e-6\n1.0 1e-6\n")
    model = tmp_path / "tube.yml"
    model.write_text(
        "project name: tube\nblood: {rho: 1060.0, mu: 0.004}\n"
        "solver: {Ccfl: 0.9, cycles: 3, convergence tolerance: 1.0}\n"
        "network:\n  - {label: a, sn: 1, tn: 2, L: 0.1, R0: 0.01, E: 4.0e5, h0: 1.0e-3,\n"
        "     inlet: Q, inlet file: q.dat, inlet number: 1, outlet: reflection, Rt: 0.0}\n")
    out = tmp_path / "out" / "tube.yaml"
    env = {**os.environ, "PYTHONPATH": str(Path(vesselnet.__file__).resolve().parents[1])}

    def main(*args):
        return subprocess.run([sys.executable, "-m", "vesselnet.convert.openbf", *args],
                              capture_output=True, text=True, env=env)

    run = main(str(model), "-o", str(out))
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == f"wrote {out}"
    assert out.read_text() == convert_file(model, tmp_path / "direct" / "tube.yaml").read_text()
    assert (out.parent / "q.dat").exists()
    bad = main(str(tmp_path / "missing.yml"), "-o", str(out))
    assert bad.returncode == 2 and "cannot read the openBF model" in bad.stdout
