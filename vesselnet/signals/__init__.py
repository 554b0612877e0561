"""Time-dependent boundary signals (being split into modules)."""

from .parse import *  # noqa: F401,F403
from .parse import EXPRESSION_ALLOWED, SIGNAL_FORMS, __all__  # noqa: F401
