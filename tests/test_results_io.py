"""Saving results (results.npz + results.json) and loading them back."""

import json

import numpy as np
import pytest
import yaml
from pathlib import Path

import vesselnet
from vesselnet.io.results import FORMAT, FORMAT_VERSION, load_saved, save_result

PAPER = Path(__file__).resolve().parents[1] / "networks" / "paper"
QUANTITIES = ["A", "u", "Q", "p", "w", "A_gross", "Q_gross"]


def _paper(name, cells=40, **run):
    data = yaml.safe_load((PAPER / f"{name}.yaml").read_text())
    for v in data["vessels"]:
        v["cells"] = cells
    data["run"].update(run)
    return data


@pytest.fixture(scope="module")
def result():
    data = _paper("suction-w5000", probes=[{"vessel": "distal", "position": 1.0},
                                           {"vessel": "proximal", "position": 4.9}])
    return vesselnet.simulate(vesselnet.load_network(data))


def test_round_trip(tmp_path, result):
    files = save_result(result, tmp_path / "r")
    assert [f.name for f in files] == ["results.npz", "results.json"]
    saved = load_saved(tmp_path / "r")
    np.testing.assert_array_equal(saved["times"], result.times)
    for v in ("proximal", "distal"):
        np.testing.assert_array_equal(saved["x"][v], result.x(v))
        assert set(saved["fields"][v]) == set(QUANTITIES)
        for q in QUANTITIES:
            np.testing.assert_array_equal(saved["fields"][v][q], result.field(v, q))
    assert set(saved["probes"]) == {("distal", 1.0), ("proximal", 4.9)}
    for (v, pos), data in saved["probes"].items():
        for q in QUANTITIES:
            t, vals = result.probe(v, pos, q)
            np.testing.assert_array_equal(data["t"], t)
            np.testing.assert_array_equal(data[q], vals)
    assert saved["node_state"] == {}


def test_json_metadata(tmp_path, result):
    save_result(result, tmp_path)
    meta = json.loads((tmp_path / "results.json").read_text())
    assert meta["format"] == FORMAT and meta["format_version"] == FORMAT_VERSION
    assert meta["vesselnet_version"] == vesselnet.__version__
    assert meta["network"]["name"] == "suction-w5000" and meta["units"] == "cgs"
    assert meta["unit_labels"]["pressure"] == "dyne/cm^2"
    assert meta["quantities"]["Q_gross"]["unit"] == "cm^3/s"
    assert meta["quantities"]["p"]["unit"] == "dyne/cm^2"
    assert [(v["name"], v["cells"], v["length"]) for v in meta["vessels"]] == [
        ("proximal", 40, 5.0), ("distal", 40, 5.0)]
    assert meta["vessels"][0]["catheter_radius"] == 0.1
    assert meta["vessels"][1]["catheter_radius"] is None
    assert meta["stats"]["steps"] == result.stats["steps"]
    assert meta["complete"] is True and meta["error"] is None
    keys = set(np.load(tmp_path / "results.npz").files)
    assert {"times", "proximal/Q", "distal/A_gross", "x/distal", "probe/distal@1.0/t"} <= keys


def test_npz_readable_without_vesselnet(tmp_path, result):
    save_result(result, tmp_path)
    with np.load(tmp_path / "results.npz", allow_pickle=False) as data:
        assert data["distal/Q"].shape == (len(result.times), 40)


def test_partial_result_is_marked(tmp_path):
    data = _paper("suction-w10000")
    data["vessels"][0]["catheter"]["velocity"] = -1.0e5
    with pytest.raises(vesselnet.SimulationError) as info:
        vesselnet.simulate(vesselnet.load_network(data))
    save_result(info.value.result, tmp_path, error=str(info.value))
    saved = load_saved(tmp_path)
    assert saved["meta"]["complete"] is False and "tip" in saved["meta"]["error"]
    assert saved["times"][-1] == pytest.approx(info.value.time)


def _tube(*names):
    v = {"radius": 0.5, "wall": {"beta": 1e5}, "cells": 3, "length": 1.0}
    nodes = [f"n{i}" for i in range(len(names) + 1)]
    return vesselnet.load_network({
        "name": "t", "units": "si", "blood": {"density": 1000.0},
        "vessels": [{"name": n, "from": nodes[i], "to": nodes[i + 1], **v}
                    for i, n in enumerate(names)],
        "nodes": {n: {"type": "neumann" if i in (0, len(names)) else "junction"}
                  for i, n in enumerate(nodes)}})


def test_odd_vessel_names(tmp_path):
    res = vesselnet.simulate(_tube("a/b", "100%"), t_end=1e-4)
    save_result(res, tmp_path)
    saved = load_saved(tmp_path)
    assert set(saved["fields"]) == {"a/b", "100%"}
    np.testing.assert_array_equal(saved["fields"]["a/b"]["A"], res.field("a/b", "A"))


def test_key_collision_is_an_error(tmp_path):
    res = vesselnet.simulate(_tube("x", "A"), t_end=1e-4)  # "x/A": area of x, or x of A?
    with pytest.raises(ValueError, match="x/A"):
        save_result(res, tmp_path)


def test_not_a_results_folder(tmp_path, result):
    save_result(result, tmp_path)
    meta = json.loads((tmp_path / "results.json").read_text())
    meta["format"] = "something else"
    (tmp_path / "results.json").write_text(json.dumps(meta))
    with pytest.raises(ValueError, match="not a vesselnet results file"):
        load_saved(tmp_path)
    meta["format"], meta["format_version"] = FORMAT, FORMAT_VERSION + 1
    (tmp_path / "results.json").write_text(json.dumps(meta))
    with pytest.raises(ValueError, match="newer"):
        load_saved(tmp_path)
    with pytest.raises(FileNotFoundError):
        load_saved(tmp_path / "missing")
