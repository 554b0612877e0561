"""Convert openBF models into vesselnet networks (being split into modules)."""

from .mapping import *  # noqa: F401,F403
from .mapping import __all__  # noqa: F401
