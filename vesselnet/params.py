"""Declarations of the parameters a component accepts.

Each configurable component (a node condition, for instance) declares its
parameters once as :class:`Param` objects; validation of network files, the
``vesselnet check`` listing and the YAML reference are derived from them.

>>> r = Param("number", "peripheral resistance", unit="pressure*time/volume", minimum=0,
...           exclusive_minimum=True)
>>> r.check(-1.0)
'must be > 0'
>>> r.allowed()
'a number > 0 [pressure*time/volume]'
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Integral, Real
from typing import Any

__all__ = ["REQUIRED", "Param"]


class _Required:
    def __repr__(self) -> str:
        return "REQUIRED"


#: Marker for a parameter without default.
REQUIRED: Any = _Required()

_KINDS = ("number", "integer", "boolean", "choice", "signal")


@dataclass(frozen=True)
class Param:
    """One declared parameter.

    Parameters
    ----------
    kind : {'number', 'integer', 'boolean', 'choice', 'signal'}
        ``signal`` accepts anything :func:`vesselnet.signals.parse_signal`
        accepts (a number, a table file, a sine, an expression in ``t``).
    doc : str
        One line describing the parameter.
    unit : str
        Physical dimension in the network's unit system, e.g. ``"pressure"``.
    default : object
        Value used when the key is absent; :data:`REQUIRED` if it must be given.
    minimum, maximum : float, optional
        Inclusive bounds (exclusive with ``exclusive_minimum``/``exclusive_maximum``).
    choices : tuple of str
        Allowed values for ``kind='choice'``.
    """

    kind: str
    doc: str
    unit: str = ""
    default: Any = REQUIRED
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    exclusive_maximum: bool = False
    choices: tuple[str, ...] = ()

    def __post_init__(self):
        if self.kind not in _KINDS:
            raise ValueError(f"Param kind {self.kind!r} not in {_KINDS}")

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    def allowed(self) -> str:
        """What is accepted, in words (used in error messages and listings)."""
        if self.kind == "choice":
            return "one of " + ", ".join(repr(c) for c in self.choices)
        if self.kind == "boolean":
            return "true or false"
        if self.kind == "signal":
            text = ("a number, {file: PATH, period: T}, {sine: {amplitude, frequency, phase, "
                    "offset}} or {expression: \"... t ...\"}")
        else:
            text = "an integer" if self.kind == "integer" else "a number"
            bounds = []
            if self.minimum is not None:
                bounds.append(f"{'>' if self.exclusive_minimum else '>='} {self.minimum:g}")
            if self.maximum is not None:
                bounds.append(f"{'<' if self.exclusive_maximum else '<='} {self.maximum:g}")
            if bounds:
                text += " " + " and ".join(bounds)
        return text + (f" [{self.unit}]" if self.unit else "")

    def check(self, value: Any) -> str | None:
        """Return a problem message for ``value``, or None if it is acceptable.

        ``signal`` values are only checked for their basic shape here; the
        signal parser reports the details.
        """
        if self.kind == "choice":
            return None if value in self.choices else f"{value!r} is not allowed"
        if self.kind == "boolean":
            return None if isinstance(value, bool) else f"{value!r} is not a boolean"
        if self.kind == "signal":
            if isinstance(value, bool) or not isinstance(value, (Real, dict)) and not callable(value):
                return f"{value!r} is not a signal"
            return None
        if isinstance(value, bool) or not isinstance(value, Real):
            return f"{value!r} is not a number"
        if self.kind == "integer" and not isinstance(value, Integral):
            return f"{value!r} is not an integer"
        if not math.isfinite(value):
            return f"{value!r} is not finite"
        if self.minimum is not None:
            if value < self.minimum or (self.exclusive_minimum and value == self.minimum):
                return f"must be {'>' if self.exclusive_minimum else '>='} {self.minimum:g}"
        if self.maximum is not None:
            if value > self.maximum or (self.exclusive_maximum and value == self.maximum):
                return f"must be {'<' if self.exclusive_maximum else '<='} {self.maximum:g}"
        return None
