"""``python -m vesselnet``: the command line of :mod:`vesselnet.cli`."""

from .cli import main

if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
