"""``python -m vesselnet.convert.openbf``: convert a model, or regenerate the shipped networks."""

from __future__ import annotations

from ...errors import ConfigError
from .shipped import regenerate_shipped
from .writer import convert_file


def _main(argv=None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m vesselnet.convert.openbf",
                                description="Convert openBF models, or regenerate the "
                                            "networks shipped in networks/.")
    p.add_argument("model", nargs="?", help="openBF model file")
    p.add_argument("-o", "--output", help="network file to write")
    p.add_argument("--regenerate", action="store_true",
                   help="rewrite the shipped networks from the reference data in reference-data/")
    p.add_argument("--reference-data", default=None, help="the reference-data folder")
    args = p.parse_args(argv)
    try:
        if args.regenerate:
            for path in regenerate_shipped(args.reference_data):
                print(f"wrote {path}")
            return 0
        if not args.model or not args.output:
            p.error("give MODEL and -o OUT, or --regenerate")
        print(f"wrote {convert_file(args.model, args.output)}")
    except ConfigError as err:
        print(err)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(_main())
