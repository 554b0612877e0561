"""Tests of vesselnet.signals: boundary signals of time."""

import math
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vesselnet.errors import ConfigError, Problem
from vesselnet.signals import (
    CallableSignal,
    Constant,
    Expression,
    Signal,
    SignalRangeError,
    Sine,
    Table,
    evaluate_all,
    parse_signal,
)


def write(path, text):
    path.write_text(text, encoding="utf-8")
    return path


def problems_of(spec, **kw):
    with pytest.raises(ConfigError) as info:
        parse_signal(spec, **kw)
    probs = info.value.problems
    assert probs and all(isinstance(p, Problem) for p in probs)
    return probs


# ------------------------------------------------------------------ constant


def test_constant_number_and_types():
    s = parse_signal(1333.2)
    assert isinstance(s, Constant)
    assert s(0.0) == 1333.2 and isinstance(s(0.0), float)
    out = s(np.linspace(0, 1, 5))
    assert isinstance(out, np.ndarray) and out.shape == (5,)
    assert np.all(out == 1333.2)
    assert parse_signal(3)(1.0) == 3.0
    assert parse_signal(np.float32(2.5))(1.0) == 2.5
    assert "1333.2" in s.describe()


def test_constant_numeric_string_from_yaml():
    # PyYAML reads `1e4` (no dot) as the string "1e4"
    assert parse_signal("1e4")(0.3) == 1e4


@pytest.mark.parametrize("bad", [True, "abc", float("nan"), float("inf"), None, [1, 2]])
def test_constant_bad(bad):
    probs = problems_of(bad, path="nodes.inlet.pressure", file="net.yaml", line=4)
    p = probs[0]
    assert p.path == "nodes.inlet.pressure"
    assert p.file == "net.yaml" and p.line == 4
    assert "expression" in p.allowed and "file" in p.allowed


def test_string_formula_hint():
    (p,) = problems_of("sin(t)", path="x")
    assert "{expression:" in p.message


# ------------------------------------------------------------------ sine


def test_sine_values():
    s = parse_signal(
        {"sine": {"amplitude": 2.0, "frequency": 1.5, "phase": 0.3, "offset": 10.0}}
    )
    assert isinstance(s, Sine)
    for t in (0.0, 0.1, 0.77, 3.0):
        assert s(t) == pytest.approx(10.0 + 2.0 * math.sin(2 * math.pi * 1.5 * t + 0.3))


def test_sine_defaults():
    s = parse_signal({"sine": {"amplitude": 1.0, "frequency": 0.25}})
    assert s.phase == 0.0 and s.offset == 0.0
    assert s(1.0) == pytest.approx(1.0)
    assert s(0.0) == 0.0


def test_sine_problems():
    probs = problems_of(
        {"sine": {"amplitude": "x", "freq": 1.0, "offset": float("inf")}},
        path="nodes.a.inflow",
    )
    paths = {p.path for p in probs}
    assert "nodes.a.inflow.sine.amplitude" in paths
    assert "nodes.a.inflow.sine.freq" in paths  # unknown key
    assert "nodes.a.inflow.sine.frequency" in paths  # missing
    assert "nodes.a.inflow.sine.offset" in paths
    unknown = next(p for p in probs if p.path.endswith("freq"))
    assert "frequency" in unknown.allowed


def test_sine_not_mapping():
    (p,) = problems_of({"sine": 3.0}, path="q")
    assert p.path == "q.sine"


# ------------------------------------------------------------------ table


def test_table_file_linear_interpolation(tmp_path):
    write(tmp_path / "p.csv", "# t  p\n0.0, 1.0\n1.0 3.0\n\n2.0\t  2.0  # end\n")
    s = parse_signal({"file": "p.csv"}, base_dir=tmp_path)
    assert isinstance(s, Table)
    assert s.period is None
    np.testing.assert_array_equal(s.times, [0.0, 1.0, 2.0])
    np.testing.assert_array_equal(s.values, [1.0, 3.0, 2.0])
    assert s(0.5) == 2.0
    assert s(1.5) == 2.5
    assert s(0.0) == 1.0 and s(2.0) == 2.0
    assert "p.csv" in s.describe()


def test_table_relative_to_base_dir_and_absolute(tmp_path, monkeypatch):
    sub = tmp_path / "net"
    (sub / "data").mkdir(parents=True)
    write(sub / "data" / "q.txt", "0 0\n1 10\n")
    s = parse_signal({"file": "data/q.txt"}, base_dir=sub)
    assert s(0.5) == 5.0
    assert s.file == str(sub / "data" / "q.txt")
    # absolute path ignores base_dir
    s2 = parse_signal({"file": str(sub / "data" / "q.txt")}, base_dir=tmp_path / "elsewhere")
    assert s2(0.25) == 2.5
    # relative to base_dir, not to the working directory
    monkeypatch.chdir(tmp_path)
    (p,) = problems_of({"file": "data/q.txt"}, base_dir=tmp_path / "other", path="n.q")
    assert p.path == "n.q.file" and "not found" in p.message
    # without base_dir: the working directory
    monkeypatch.chdir(sub)
    assert parse_signal({"file": "data/q.txt"})(1.0) == 10.0


def test_table_missing_file(tmp_path):
    (p,) = problems_of(
        {"file": "nope.csv"}, base_dir=tmp_path, path="nodes.in.inflow", file="net.yaml", line=9
    )
    assert p.path == "nodes.in.inflow.file"
    assert "nope.csv" in p.message and "not found" in p.message
    assert p.file == "net.yaml" and p.line == 9


def test_table_non_increasing_times_names_file_and_line(tmp_path):
    f = write(tmp_path / "bad.csv", "# header\n0.0 1\n0.5 2\n\n0.5 3\n0.4 4\n")
    (p,) = problems_of({"file": "bad.csv"}, base_dir=tmp_path, path="nodes.a.pressure")
    assert p.file == str(f)
    assert p.line == 5
    assert str(f) in p.message and "line 5" in p.message and "increasing" in p.message
    text = str(ConfigError([p]))
    assert f"{f}:5" in text and "nodes.a.pressure.file" in text


def test_table_bad_rows(tmp_path):
    f = write(tmp_path / "rows.csv", "0 1\n1 2 3\nx, 4\n2 5\n")
    probs = problems_of({"file": "rows.csv"}, base_dir=tmp_path)
    assert [p.line for p in probs] == [2, 3]
    assert all(p.file == str(f) for p in probs)
    assert "2 columns" in probs[0].message


def test_table_too_few_rows_and_nonfinite(tmp_path):
    write(tmp_path / "one.csv", "# nothing much\n0 1\n")
    (p,) = problems_of({"file": "one.csv"}, base_dir=tmp_path)
    assert "at least 2 rows" in p.message
    write(tmp_path / "nan.csv", "0 1\n1 nan\n")
    (p,) = problems_of({"file": "nan.csv"}, base_dir=tmp_path)
    assert p.line == 2 and "finite" in p.message


def test_table_unknown_key_and_bad_period(tmp_path):
    write(tmp_path / "q.csv", "0 0\n1 1\n")
    probs = problems_of(
        {"file": "q.csv", "perod": 1.0}, base_dir=tmp_path, path="n.q", file="net.yaml", line=3
    )
    assert [p.path for p in probs] == ["n.q.perod"]
    assert "period" in probs[0].allowed
    for bad in (0, -1.0, "soon", float("nan")):
        (p,) = problems_of({"file": "q.csv", "period": bad}, base_dir=tmp_path, path="n.q")
        assert p.path == "n.q.period"


def test_problems_collected_together(tmp_path):
    probs = problems_of({"file": "missing.csv", "period": -1, "extra": 1}, base_dir=tmp_path)
    assert {p.path for p in probs} == {"file", "period", "extra"}


def test_table_range_error(tmp_path):
    f = write(tmp_path / "q.csv", "0.1 0\n0.9 1\n")
    s = parse_signal({"file": "q.csv"}, base_dir=tmp_path)
    with pytest.raises(SignalRangeError) as info:
        s(1.5)
    err = info.value
    assert isinstance(err, ValueError)
    msg = str(err)
    assert str(f) in msg and "0.1" in msg and "0.9" in msg and "1.5" in msg
    assert err.t_first == 0.1 and err.t_last == 0.9 and err.time == 1.5
    with pytest.raises(SignalRangeError, match="0.05"):
        s(np.array([0.5, 0.05]))
    with pytest.raises(SignalRangeError):
        s(float("nan"))
    # ends are included, rounding noise is tolerated
    assert s(0.9) == 1.0
    assert s(0.9 * (1 + 1e-15)) == 1.0


def test_periodic_table_wraps_around(tmp_path):
    # table starts after 0 and ends before the period: interpolate across the wrap
    write(tmp_path / "q.csv", "0.2 2\n0.6 6\n")
    s = parse_signal({"file": "q.csv", "period": 1.0}, base_dir=tmp_path)
    assert s.period == 1.0
    assert s(0.4) == pytest.approx(4.0)
    # between 0.6 (6) and 1.2 (2): linear in the gap of length 0.6
    assert s(0.9) == pytest.approx(4.0)
    assert s(0.0) == pytest.approx(6 - 4 * 0.4 / 0.6)
    assert s(0.1) == pytest.approx(6 - 4 * 0.5 / 0.6)
    assert s(1.4) == pytest.approx(4.0)
    assert s(-0.6) == pytest.approx(4.0)
    assert s(10.2) == pytest.approx(2.0)
    assert s(7.6) == pytest.approx(6.0)


def test_periodic_table_closed_period():
    s = Table([0.0, 0.5, 1.0], [1.0, 3.0, 1.0], period=1.0)
    assert s(0.25) == 2.0
    assert s(1.25) == 2.0
    assert s(2.0) == 1.0
    assert s(100.75) == pytest.approx(2.0)


def test_periodic_table_longer_than_period(tmp_path):
    write(tmp_path / "q.csv", "0 0\n2 1\n")
    (p,) = problems_of({"file": "q.csv", "period": 1.0}, base_dir=tmp_path)
    assert "period" in p.message


def test_table_from_arrays_validation():
    with pytest.raises(ValueError, match="increasing"):
        Table([0.0, 0.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="length"):
        Table([0.0, 1.0], [1.0])
    with pytest.raises(ValueError, match="period"):
        Table([0.0, 1.0], [1.0, 2.0], period=0.0)
    t = Table([0.0, 1.0], [1.0, 2.0])
    with pytest.raises(ValueError):
        t.times[0] = 5.0  # read-only


def test_table_from_file_classmethod(tmp_path):
    write(tmp_path / "q.csv", "0,1\n1,3\n")
    s = Table.from_file("q.csv", period=2.0, base_dir=tmp_path)
    assert s(1.5) == 2.0
    with pytest.raises(ConfigError):
        Table.from_file("none.csv", base_dir=tmp_path)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-50, 50, allow_nan=False), min_size=1, max_size=30),
    st.floats(0.05, 0.95),
)
def test_periodic_table_is_periodic_and_vectorised(ts, start):
    tab = Table([start, start + 0.3, start + 0.7], [1.0, -2.0, 5.0], period=1.0)
    t = np.array(ts)
    vec = tab(t)
    scal = np.array([tab(x) for x in ts])
    np.testing.assert_array_equal(vec, scal)
    np.testing.assert_allclose(tab(t + 3.0), vec, atol=1e-9)
    assert np.all(vec >= -2.0 - 1e-12) and np.all(vec <= 5.0 + 1e-12)


# ------------------------------------------------------------------ expression


def test_expression_values():
    s = parse_signal({"expression": "8e4*sin(2*pi*t)"})
    assert isinstance(s, Expression)
    assert s(0.25) == pytest.approx(8e4)
    assert isinstance(s(0.25), float)
    s = parse_signal({"expression": "-t**2 + 3 % 2 - e + abs(-1) + maximum(t, 0.5)"})
    assert s(0.0) == pytest.approx(1 + 1 - math.e + 0.5)
    assert s(2.0) == pytest.approx(-4 + 1 - math.e + 1 + 2)
    step = Expression("heaviside(t - 1, 0.5)")
    assert step(np.array([0.0, 1.0, 2.0])).tolist() == [0.0, 0.5, 1.0]


def test_expression_constant_is_folded_and_broadcast():
    s = Expression("2*pi + 1")
    assert s(0.3) == pytest.approx(2 * math.pi + 1)
    out = s(np.zeros((2, 3)))
    assert out.shape == (2, 3) and np.allclose(out, 2 * math.pi + 1)


EXPRESSIONS = [
    "8e4*sin(2*pi*t)",
    "1e4 + 2e3*cos(2*pi*1.2*t + 0.3)",
    "exp(-t)*sqrt(t*t + 1) - log(2 + t**2)",
    "tanh(5*(t - 0.5)) + arctan(t) + minimum(t, 0.3)",
    "(t % 0.8)**2 / 0.64",
    "3",
]


@pytest.mark.parametrize("source", EXPRESSIONS)
def test_expression_vectorised_equals_scalar(source):
    s = parse_signal({"expression": source})
    t = np.linspace(0.0, 2.0, 37)
    vec = s(t)
    assert vec.shape == t.shape
    scal = np.array([s(float(x)) for x in t])
    np.testing.assert_allclose(vec, scal, rtol=1e-14, atol=0)
    grid = s(t.reshape(37, 1))
    assert grid.shape == (37, 1)
    np.testing.assert_allclose(grid.ravel(), vec, rtol=1e-14, atol=0)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=1, max_size=20))
def test_expression_vectorised_hypothesis(ts):
    s = Expression("1e4 + 2e3*sin(2*pi*t + 0.1)*exp(-abs(t)/100)")
    vec = s(np.array(ts))
    scal = np.array([s(x) for x in ts])
    np.testing.assert_allclose(vec, scal, rtol=1e-13, atol=1e-9)


MALICIOUS = [
    "__import__('os')",
    "__import__('os').system('echo hacked')",
    "t.__class__",
    "t.__class__.__mro__[1].__subclasses__()",
    "(lambda: 1)()",
    "open('x')",
    "eval('1')",
    "x + 1",
    "np.sin(t)",
    "sin.__globals__",
    "'a' * 3",
    "[t]",
    "t[0]",
    "t if t else 1",
    "t > 1",
    "sin(t, out=t)",
    "sin(*t)",
    "sin",
    "sin(t, t)",
    "__builtins__",
    "(t := 1)",
    "t << 2",
    "f'{t}'",
    "",
    "1 +",
    "True + t",
    "1j*t",
]


@pytest.mark.parametrize("source", MALICIOUS)
def test_malicious_or_invalid_expressions_rejected(source):
    (p,) = problems_of(
        {"expression": source}, path="nodes.inlet.pressure", file="net.yaml", line=12
    )
    assert p.path == "nodes.inlet.pressure.expression"
    assert p.file == "net.yaml" and p.line == 12
    assert "sin" in p.allowed and "pi" in p.allowed and "t" in p.allowed
    with pytest.raises(ValueError):
        Expression(source)


def test_expression_messages_are_specific():
    (p,) = problems_of({"expression": "t.__class__"})
    assert "attribute" in p.message
    (p,) = problems_of({"expression": "open('x')"})
    assert "'open'" in p.message and "not allowed" in p.message
    (p,) = problems_of({"expression": "(lambda: 1)()"})
    assert "call" in p.message
    (p,) = problems_of({"expression": "y*t"})
    assert "'y'" in p.message


def test_expression_not_string_and_too_long():
    (p,) = problems_of({"expression": 3.0}, path="a")
    assert p.path == "a.expression" and "string" in p.message
    with pytest.raises(ValueError, match="longer"):
        Expression("t+" * 2000 + "t")


def test_expression_unknown_key():
    (p,) = problems_of({"expression": "t", "period": 1.0}, path="a")
    assert p.path == "a.period" and "expression" in p.allowed


# ------------------------------------------------------------------ callables, mappings


def test_callable_signal():
    s = parse_signal(lambda t: 2.0 * t + 1.0)
    assert isinstance(s, CallableSignal)
    assert s(1.0) == 3.0 and isinstance(s(1.0), float)
    np.testing.assert_array_equal(s(np.array([0.0, 1.0])), [1.0, 3.0])
    # scalar-only callables are applied element by element
    m = parse_signal(math.sin)
    t = np.linspace(0, 1, 4)
    np.testing.assert_allclose(m(t), np.sin(t))
    # constant-returning callables are broadcast
    np.testing.assert_array_equal(CallableSignal(lambda t: 5.0)(t), np.full(4, 5.0))
    with pytest.raises(TypeError):
        CallableSignal(3.0)


def test_signal_passes_through():
    s = Sine(1.0, 1.0)
    assert parse_signal(s) is s


def test_mapping_form_errors():
    (p,) = problems_of({"value": 3}, path="a.b")
    assert p.path == "a.b" and "file" in p.allowed
    (p,) = problems_of({"sine": {"amplitude": 1, "frequency": 1}, "expression": "t"}, path="a")
    assert "only one" in p.message


# ------------------------------------------------------------------ batch


def test_batch_and_evaluate_all(tmp_path):
    write(tmp_path / "q.csv", "0 0\n1 10\n")
    sigs = [
        parse_signal(2.0),
        parse_signal({"file": "q.csv", "period": 1.0}, base_dir=tmp_path),
        parse_signal({"sine": {"amplitude": 1.0, "frequency": 0.25}}),
        parse_signal({"expression": "t*t"}),
        parse_signal(lambda t: -t),
    ]
    out = Signal.batch(sigs, 0.5)
    assert out.dtype == float and out.shape == (5,)
    np.testing.assert_allclose(out, [2.0, 5.0, math.sin(math.pi / 4), 0.25, -0.5])
    np.testing.assert_array_equal(evaluate_all(sigs, 0.5), out)
    assert evaluate_all([], 0.0).shape == (0,)


def test_describe_and_repr(tmp_path):
    for s in (Constant(1), Sine(1, 2), Expression("t"), CallableSignal(abs),
              Table([0, 1], [0, 1], period=2)):
        assert isinstance(s.describe(), str) and s.describe()
        assert type(s).__name__ in repr(s)
    assert "period 2" in Table([0, 1], [0, 1], period=2).describe()
