"""Reading openBF's files: the model, its key version, its inlet tables, a run's cycles.

:func:`read_model` reads the YAML model with line numbers (for ``file:line``
in every :class:`~vesselnet.errors.ConfigError`), :func:`detect_version`
tells openBF 1.x keys from 2.x keys, :func:`_read_table` reads an inlet table
as openBF interpolates it, and :func:`converged_cycles` reads how many
cycles openBF ran from its ``.conv`` output.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from pathlib import Path

from ...errors import ConfigError, Problem

__all__ = ["read_model", "detect_version", "converged_cycles"]


def read_model(path) -> tuple[dict, dict]:
    """Read an openBF YAML model: ``(data, lines)``.

    Duplicate keys are rejected and ``1e4``/``500.e3`` are read as numbers;
    ``lines`` maps key paths such as ``("network", 2, "R0")`` to 1-based lines.

    Raises
    ------
    ConfigError
        If the file cannot be read or is not valid YAML.
    """
    from ...io.strict_yaml import load_located

    file = os.fspath(path)
    try:
        text = Path(file).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise ConfigError([Problem("", f"cannot read the openBF model: {reason}",
                                   "a readable UTF-8 YAML file", file)]) from None
    problems: list[Problem] = []
    data, lines = load_located(text, file, problems=problems)
    if problems:
        raise ConfigError(problems)
    return data, dict(lines)


def detect_version(model: Mapping) -> str:
    """``"1"`` for openBF 1.x keys (with spaces), ``"2"`` for 2.x keys (underscores).

    >>> detect_version({"project name": "x"}), detect_version({"project_name": "x"})
    ('1', '2')
    """
    if not isinstance(model, Mapping):
        return "2"
    if "project name" in model:
        return "1"
    if "project_name" in model or "inlet_file" in model:
        return "2"
    solver = model.get("solver")
    if isinstance(solver, Mapping):
        if "convergence tolerance" in solver:
            return "1"
        if "convergence_tolerance" in solver:
            return "2"
    net = model.get("network")
    if isinstance(net, list) and any(isinstance(v, Mapping) and ("inlet" in v or "inlet file" in v)
                                     for v in net):
        return "1"
    return "2"


def _read_table(path: Path):
    """Rows ``[(t, value), ...]`` of an openBF inlet table, whether the file is
    already a plain two-column table vesselnet reads as is, and the (1-based)
    data rows dropped because their time does not increase.

    openBF interpolates linearly on the first interval ``[t_i, t_i+1]`` that
    holds ``t``; a row that steps back in time (digitised waveforms have a
    few) is then only an interpolation anchor just after the previous row.
    Dropping it gives a table of increasing times that differs from openBF's
    lookup only between those two rows.
    """
    text = path.read_text(encoding="utf-8")
    rows = []
    plain = True
    for lineno, line in enumerate(text.splitlines(), 1):
        body = line.split("#", 1)[0].strip()
        if not body:
            continue
        fields = [f for f in re.split(r"[\s,;]+", body) if f]
        try:
            numbers = [float(f) for f in fields]
        except ValueError:
            raise ValueError(f"{path}:{lineno}: not a row of numbers: {line.strip()!r}") from None
        if len(numbers) < 2:
            raise ValueError(f"{path}:{lineno}: needs two columns (t, value), got {len(numbers)}")
        if len(numbers) != 2 or ";" in body:
            plain = False
        rows.append((numbers[0], numbers[1]))
    if len(rows) < 2:
        raise ValueError(f"{path}: an inlet table needs at least 2 rows, got {len(rows)}")
    kept, dropped = [rows[0]], []
    for k, row in enumerate(rows[1:], 2):
        if row[0] > kept[-1][0]:
            kept.append(row)
        else:
            dropped.append(k)
    if dropped:
        plain = False
    if len(kept) < 2:
        raise ValueError(f"{path}: an inlet table needs at least 2 increasing times")
    return kept, plain, dropped


_CONV = re.compile(r"(?:(Converged) after (\d+) iterations?|Not converged after (\d+) cycles?)")


def converged_cycles(path) -> int:
    """Cardiac cycles that openBF 1.x simulated, read from its ``<project>.conv`` file.

    openBF writes "Converged after N iterations" when the cycle-to-cycle
    change fell below its tolerance after N comparisons: the first comparison
    is made at the end of cycle 2, so it ran ``N + 1`` cycles (and its
    ``.last`` files hold cycle ``N + 1``).  "Not converged after N cycles"
    means it stopped at its ``cycles`` cap N.

    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "x.conv"
    >>> _ = f.write_text("Converged after 15 iterations")
    >>> converged_cycles(f)
    16

    Raises
    ------
    ValueError
        If the file holds neither sentence.
    """
    text = Path(path).read_text(encoding="utf-8")
    m = _CONV.search(text)
    if m is None:
        raise ValueError(f"{path}: not an openBF .conv file (expected 'Converged after N "
                         f"iterations'), got {text.strip()[:80]!r}")
    return int(m.group(2)) + 1 if m.group(1) else int(m.group(3))
