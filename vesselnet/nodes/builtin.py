"""Imports the built-in node conditions so that they register themselves."""

from . import catheter_tip, junction, neumann  # noqa: F401
