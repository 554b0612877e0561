"""Tests of the strict, located YAML loader."""

import pytest

from vesselnet.errors import ConfigError
from vesselnet.io.strict_yaml import format_path, load_located, parse_path


def test_plain_data_and_lines():
    text = (
        "name: net\n"             # 1
        "vessels:\n"              # 2
        "  - name: a\n"           # 3
        "    radius: 0.5\n"       # 4
        "  - name: b\n"           # 5
        "    radius:\n"           # 6
        "      proximal: 0.4\n"   # 7
        "nodes: {x: {type: neumann}}\n"  # 8
    )
    data, lines = load_located(text, "net.yaml")
    assert data == {"name": "net",
                    "vessels": [{"name": "a", "radius": 0.5},
                                {"name": "b", "radius": {"proximal": 0.4}}],
                    "nodes": {"x": {"type": "neumann"}}}
    assert lines[()] == 1
    assert lines[("name",)] == 1
    assert lines[("vessels", 0)] == 3
    assert lines[("vessels", 1, "radius")] == 6
    assert lines[("vessels", 1, "radius", "proximal")] == 7
    assert lines[("nodes", "x", "type")] == 8


def test_all_duplicate_keys_are_reported():
    text = ("a: 1\n"
            "b:\n"
            "  c: 1\n"
            "  c: 2\n"
            "a: 3\n"
            "d: [{e: 1, e: 2}]\n")
    with pytest.raises(ConfigError) as info:
        load_located(text, "dup.yaml")
    found = {(p.path, p.line) for p in info.value.problems}
    assert found == {("b.c", 4), ("a", 5), ("d[0].e", 6)}
    assert all(p.file == "dup.yaml" for p in info.value.problems)
    assert "first given on line 1" in str(info.value)


def test_duplicates_collected_without_raising_keep_first():
    problems = []
    data, lines = load_located("a: 1\na: 2\n", "f.yaml", problems=problems)
    assert data == {"a": 1} and lines[("a",)] == 1
    assert [(p.path, p.line) for p in problems] == [("a", 2)]


def test_syntax_error_has_file_and_line():
    with pytest.raises(ConfigError) as info:
        load_located("a: 1\nb: [1, 2\nc: 3\n", "broken.yaml")
    (problem,) = info.value.problems
    assert problem.file == "broken.yaml" and problem.line is not None
    assert "YAML syntax error" in problem.message
    assert str(problem).startswith(f"broken.yaml:{problem.line}:")


def test_bad_indentation_is_a_config_error():
    with pytest.raises(ConfigError):
        load_located("a:\n  b: 1\n c: 2\n", "x.yaml")


def test_floats_without_dot_and_strings():
    data, _ = load_located("a: 1e4\nb: -2.5E-3\nc: '1e4'\nd: 3\ne: 1.5\nf: .inf\n")
    assert data == {"a": 1e4, "b": -2.5e-3, "c": "1e4", "d": 3, "e": 1.5, "f": float("inf")}
    assert isinstance(data["a"], float) and isinstance(data["d"], int)


def test_merge_keys_are_not_duplicates():
    text = ("base: &b {x: 1, y: 2}\n"
            "m:\n"
            "  <<: *b\n"
            "  x: 3\n")
    data, lines = load_located(text)
    assert data["m"] == {"x": 3, "y": 2}
    assert lines[("m", "x")] == 4 and lines[("m", "y")] == 1


def test_custom_tag_rejected_with_line():
    with pytest.raises(ConfigError) as info:
        load_located("a: 1\nb: !python/object 3\n", "t.yaml")
    assert [(p.path, p.line) for p in info.value.problems] == [("b", 2)]


def test_multiple_documents_rejected():
    with pytest.raises(ConfigError):
        load_located("a: 1\n---\nb: 2\n", "m.yaml")


def test_empty_document():
    assert load_located("# nothing\n") == (None, {})


def test_paths_round_trip():
    path = ("vessels", 1, "wall", "young_modulus")
    assert format_path(path) == "vessels[1].wall.young_modulus"
    assert parse_path(format_path(path)) == path
    assert parse_path("nodes.tip.type") == ("nodes", "tip", "type")
