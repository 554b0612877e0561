"""numba's on-disk cache of the kernels, invalidated when any kernel source changes.

numba checks only the source file of a cached function itself: a kernel of
``vesselnet/kernels.py`` that inlines a formula of ``vesselnet/model.py``, or a
node kernel of ``vesselnet/nodes/`` that calls a helper of ``kernels.py``, would
be loaded from the cache unchanged after that formula or helper was edited --
silently computing the old physics.  Here every cached function's freshness
stamp also holds a fingerprint of all the package's files that compiled code is
built from (:data:`KERNEL_SOURCES`), so an edit of any of them recompiles all
kernels.  The cache stays where numba puts it (``__pycache__`` beside the
source, or ``NUMBA_CACHE_DIR``).

This uses numba's cache classes (``numba.core.caching``); if they are not as
expected (another numba version), :func:`enable_caching` falls back to numba's
own ``cache=True``.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
#: package files whose code is compiled into the kernels (formulas, kernels, node kernels)
KERNEL_SOURCES = ("model.py", "kernels.py", "nodes/*.py")


def _fingerprint() -> str:
    digest = hashlib.sha256()
    for pattern in KERNEL_SOURCES:
        for path in sorted(_PACKAGE.glob(pattern)):
            digest.update(path.relative_to(_PACKAGE).as_posix().encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


#: fingerprint of :data:`KERNEL_SOURCES` at import
SOURCE_FINGERPRINT = _fingerprint()


def _function_cache_class():
    """numba's ``FunctionCache`` with locators whose stamp includes the fingerprint, or None."""
    try:
        from numba.core import caching
    except ImportError:  # pragma: no cover - numba without the module
        return None
    try:
        bases = list(caching.CompileResultCacheImpl._locator_classes)
        if not all(hasattr(cls, "get_source_stamp") for cls in bases):
            return None

        def stamped(cls):
            class Stamped(cls):
                def get_source_stamp(self):
                    return (super().get_source_stamp(), SOURCE_FINGERPRINT)

            Stamped.__name__ = Stamped.__qualname__ = f"Vesselnet{cls.__name__}"
            return Stamped

        class Impl(caching.CompileResultCacheImpl):
            _locator_classes = [stamped(cls) for cls in bases]

        class FunctionCache(caching.FunctionCache):
            _impl_class = Impl

        return FunctionCache
    except (AttributeError, TypeError):  # pragma: no cover - other numba internals
        return None


_FUNCTION_CACHE = _function_cache_class()


def enable_caching(dispatcher):
    """Cache the compiled ``dispatcher`` on disk (stamped with :data:`SOURCE_FINGERPRINT`)."""
    if _FUNCTION_CACHE is None:  # pragma: no cover - numba's own cache
        dispatcher.enable_caching()
    else:
        dispatcher._cache = _FUNCTION_CACHE(dispatcher.py_func)
    return dispatcher
