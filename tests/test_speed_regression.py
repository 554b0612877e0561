"""Optimised kernels give the results of the pre-optimisation implementation to round-off.

The reference arrays in ``tests/data/speed_reference.npz`` were produced by the implementation
before the speed work of issue 5 (see ``tests/data/README.md``); the cases (paper suction at
40 cells per vessel; a small network with every built-in boundary and junction type, taper,
friction and a probe, at order 1 and 2) are defined in ``tests/data/speed_reference.py``.
Every saved state, node state and probe value must agree to ``ROUND_OFF`` relative to the
magnitude of its quantity, with the same number of steps and the same save times.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

DATA = Path(__file__).resolve().parent / "data"

#: relative tolerance: a few hundred ulps of round-off accumulated over ~400 steps
ROUND_OFF = 1e-12


def _reference_module():
    spec = importlib.util.spec_from_file_location("speed_reference", DATA / "speed_reference.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


REF = _reference_module()
#: case -> (network mapping, stored arrays): first order against the pre-optimisation code,
#: second order against the settled scheme before its third speed round (README.md)
_FIRST = np.load(DATA / "speed_reference.npz")
_SECOND = np.load(DATA / "speed_reference_order2.npz")
CASES = {**{k: (v, _FIRST) for k, v in REF.cases().items()},
         **{k: (v, _SECOND) for k, v in REF.cases_order2().items()}}


def _close(name, got, want):
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape, name
    scale = np.abs(want).max()
    np.testing.assert_allclose(got, want, rtol=0, atol=ROUND_OFF * max(scale, 1e-300),
                               err_msg=name)


@pytest.mark.parametrize("case", sorted(CASES))
def test_results_match_pre_optimisation_reference(case):
    data, stored = CASES[case]
    got = REF.run(data)
    keys = {k.split("/", 1)[1] for k in stored.files if k.startswith(case + "/")}
    assert keys and keys == set(got), (sorted(keys ^ set(got)))
    assert int(got["steps"]) == int(stored[f"{case}/steps"])
    np.testing.assert_array_equal(got["times"], stored[f"{case}/times"])
    states, want = got["states"], stored[f"{case}/states"]
    for row, q in enumerate("Auw"):  # each quantity against its own magnitude
        _close(f"{case} states {q}", states[:, row], want[:, row])
    for k in sorted(keys - {"steps", "times", "states"}):
        _close(f"{case} {k}", got[k], stored[f"{case}/{k}"])


def _bench_module(name):
    path = Path(__file__).resolve().parent.parent / "bench" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"bench_{name}", path)
    mod = importlib.util.module_from_spec(spec)
    import sys

    sys.path.insert(0, str(path.parent))  # run.py imports yardstick
    try:
        spec.loader.exec_module(mod)
    finally:
        sys.path.remove(str(path.parent))
    return mod


def test_yardstick_computes_vesselnets_first_order_scheme_bit_for_bit():
    """The speed ratios of ``bench/run.py`` divide by loops of the same scheme, not a cheaper one."""
    kinds = _bench_module("run").check_yardstick(cells=120, steps=60)  # asserts equality
    assert "numba" in kinds
