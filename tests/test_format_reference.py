"""The generated format reference and the JSON Schema of network files.

Both are rendered from the declarations (:mod:`vesselnet.io.declarations`): the committed
``docs/network-format.md`` must be current, and every shipped network must validate against
the schema, while broken ones must not.
"""

import copy
import inspect
import json
from pathlib import Path

import jsonschema
import pytest

import vesselnet
from vesselnet.cli import main
from vesselnet.errors import ConfigError
from vesselnet.io import document
from vesselnet.io import keys as io_keys
from vesselnet.io.declarations import network_keys, undescribed
from vesselnet.io.reference import REFERENCE_PATH, network_reference
from vesselnet.io.schema import network_schema
from vesselnet.io.strict_yaml import load_located
from vesselnet.signals import SIGNAL_KEYS, Sine

ROOT = Path(__file__).resolve().parents[1]
NETWORKS = sorted((ROOT / "networks").rglob("*.yaml"))


def test_committed_reference_is_current():
    committed = (ROOT / REFERENCE_PATH).read_text(encoding="utf-8")
    assert committed == network_reference(), (
        "docs/network-format.md is stale: run  python -m vesselnet.io.reference")


def test_reference_lists_every_declared_key_and_node_parameter():
    text = network_reference()
    for section in (io_keys._TOP_KEYS, io_keys._VESSEL_KEYS, io_keys._RUN_KEYS,
                    io_keys._BLOOD, io_keys._SOLVER, io_keys._WALL, io_keys._CATHETER,
                    io_keys._INITIAL):
        for key in section:
            assert f"| `{key}` |" in text, key
    builtin = {k: v for k, v in vesselnet.node_types().items()
               if v.__module__.startswith("vesselnet.")}  # not the types tests register
    assert {"occlusion", "clot", "catheter-tip", "junction"} <= set(builtin)
    for name, cls in builtin.items():
        assert f"## Node type `{name}`" in text
        for p, decl in cls.parameters.items():
            assert f"| `{p}` | {decl.allowed()}".replace("||", "\\|\\|") in text, (name, p)
    for form, keys in SIGNAL_KEYS.items():
        for key in keys:
            assert f"| `{key}` |" in text, (form, key)
    assert "in radians" in text  # the sine phase


def test_every_key_has_a_declaration():
    # a key added to _TOP_KEYS, _VESSEL_KEYS or _RUN_KEYS needs a Param named _KEY in
    # vesselnet/io/keys.py, or a structured entry in vesselnet/io/declarations.py
    assert undescribed() == []
    assert [k.name for k in network_keys().keys] == list(io_keys._TOP_KEYS)


def test_signal_keys_match_the_sine():
    defaults = {k: v.default for k, v in inspect.signature(Sine).parameters.items()}
    for key, (_, _, _, default) in SIGNAL_KEYS["sine"].items():
        assert defaults[key] == (inspect.Parameter.empty if default is None else default)


# --------------------------------------------------------------------------- schema

@pytest.fixture(scope="module")
def validator():
    schema = network_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def _raw(path):
    data, _ = load_located(path.read_text(encoding="utf-8"), str(path))
    return data


@pytest.mark.parametrize("path", NETWORKS, ids=[str(p.relative_to(ROOT)) for p in NETWORKS])
def test_shipped_networks_validate(validator, path):
    errors = [f"{list(e.absolute_path)}: {e.message}" for e in validator.iter_errors(_raw(path))]
    assert errors == []


GOOD = {
    "name": "t", "units": "cgs", "blood": {"density": 1.0, "viscosity": 0.04},
    "friction": {"profile": 2},
    "vessels": [{"name": "a", "from": "in", "to": "out", "length": 10, "radius": 0.5,
                 "wall": {"beta": 2e5}, "cells": 5, "friction": "none"},
                {"name": "b", "from": "out", "to": "end", "length": 10,
                 "radius": {"proximal": 0.5, "distal": 0.4},
                 "wall": {"young_modulus": 3e6, "thickness": 0.05}, "cells": 5,
                 "catheter": {"radius": 0.1}}],
    "nodes": {"in": {"type": "pressure", "pressure": {"sine": {"amplitude": 1e3,
                                                                "frequency": 1.0}}},
              "out": {"type": "junction", "pressure": "total"},
              "end": {"type": "windkessel", "R1": 1e3, "C": 1e-5, "R2": 1e4}},
    "solver": {"order": 2, "limiter": "mc"},
    "run": {"t_end": 0.1, "save_at": [0.05], "probes": [{"vessel": "a", "position": 1.0}],
            "until_periodic": {"tolerance": 1e-3}, "period": 0.1},
}

BAD = [  # (what, change of GOOD)
    ("unknown top-level key", lambda d: d.update(unit="cgs")),
    ("missing required key", lambda d: d.pop("blood")),
    ("units not a choice", lambda d: d.update(units="mks")),
    ("negative density", lambda d: d["blood"].update(density=-1.0)),
    ("unknown vessel key", lambda d: d["vessels"][0].update(colour="red")),
    ("cells not an integer", lambda d: d["vessels"][0].update(cells="many")),
    ("wall with both forms", lambda d: d["vessels"][0]["wall"].update(young_modulus=3e6)),
    ("wall half given", lambda d: d["vessels"][1].update(wall={"thickness": 0.05})),
    ("taper missing a radius", lambda d: d["vessels"][1].update(radius={"proximal": 0.5})),
    ("friction misspelt", lambda d: d["vessels"][0].update(friction="off")),
    ("network friction profile too small", lambda d: d["friction"].update(profile=-3)),
    ("unknown node type", lambda d: d["nodes"]["out"].update(type="junktion")),
    ("unknown node parameter", lambda d: d["nodes"]["end"].update(R3=1.0)),
    ("missing node parameter", lambda d: d["nodes"]["end"].pop("R2")),
    ("node parameter out of range", lambda d: d["nodes"]["end"].update(C=0.0)),
    ("choice parameter", lambda d: d["nodes"]["out"].update(pressure="dynamic")),
    ("signal with two forms", lambda d: d["nodes"]["in"]["pressure"].update(expression="t")),
    ("sine without frequency", lambda d: d["nodes"]["in"]["pressure"]["sine"].pop("frequency")),
    ("signal table period 0", lambda d: d["nodes"]["in"].update(
        pressure={"file": "p.dat", "period": 0})),
    ("cfl above 1", lambda d: d["solver"].update(cfl=1.5)),
    ("unknown limiter", lambda d: d["solver"].update(limiter="superbee")),
    ("probe without position", lambda d: d["run"]["probes"][0].pop("position")),
    ("until_periodic quantity", lambda d: d["run"]["until_periodic"].update(quantity="T")),
    ("empty vessel list", lambda d: d.update(vessels=[])),
]


def test_good_document_passes_both(validator):
    assert list(validator.iter_errors(GOOD)) == []
    document.load_document(GOOD)


@pytest.mark.parametrize("what, change", BAD, ids=[w for w, _ in BAD])
def test_schema_rejects_what_the_checker_rejects(validator, what, change):
    doc = copy.deepcopy(GOOD)
    change(doc)
    assert list(validator.iter_errors(doc)), what
    with pytest.raises(ConfigError):
        document.load_document(doc)


def test_cli_schema_prints_the_schema(capsys):
    assert main(["schema"]) == 0
    assert json.loads(capsys.readouterr().out) == network_schema()
