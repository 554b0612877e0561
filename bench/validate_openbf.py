"""Validate vesselnet against openBF 1.x's own results and write ``docs/validation.md``.

Runs the five openBF cases (``networks/openbf/``: single-artery, bifurcation,
conjunction, aspirator, adan56) at orders 1 and 2 for as many cycles as openBF
ran, compares the last cycle at mid-vessel with openBF's ``.last`` files
(:mod:`vesselnet.validation.openbf`, Boileau et al.'s metrics), and writes the
tables between the markers of ``docs/validation.md`` and the figures
``docs/figures/validation_*.png``.  Each run is cached as
``<cache>/<case>_o<order>.npz``; ``--reuse`` takes cached runs instead of
running again (to re-render the report).

Usage::

    python bench/validate_openbf.py                     # everything (ADAN56: minutes)
    python bench/validate_openbf.py --cases single-artery bifurcation --orders 2
    python bench/validate_openbf.py --reuse             # re-render from the cache

The reference data are found as ``$VESSELNET_REFERENCE_DATA`` or
``../shared/reference-data`` beside the repository.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(REPO))

from vesselnet.validation import openbf as vo  # noqa: E402

DOC = REPO / "docs" / "validation.md"
FIGS = REPO / "docs" / "figures"
BEGIN, END = "<!-- BEGIN GENERATED: bench/validate_openbf.py -->", \
    "<!-- END GENERATED: bench/validate_openbf.py -->"


def run_all(cases, orders, cache: Path, reuse: bool, progress: bool):
    runs, refs = {}, {}
    for case in cases:
        refs[case] = vo.load_reference(case)
        for order in orders:
            path = cache / f"{case}_o{order}.npz"
            if reuse and path.exists():
                runs[case, order] = vo.CaseRun.load(path)
                print(f"{case:14s} order {order}: cached ({path})", flush=True)
                continue
            t0 = time.perf_counter()
            run = vo.run_case(case, order, ref=refs[case], progress=progress)
            run.save(path)
            runs[case, order] = run
            print(f"{case:14s} order {order}: {run.cycles} cycles, {run.stats.get('steps', 0):.0f} "
                  f"steps, {time.perf_counter() - t0:.1f} s", flush=True)
    return runs, refs


def write_doc(text: str):
    doc = DOC.read_text(encoding="utf-8") if DOC.exists() else f"# Validation\n\n{BEGIN}\n{END}\n"
    if BEGIN not in doc or END not in doc:
        doc = doc.rstrip("\n") + f"\n\n{BEGIN}\n{END}\n"
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    DOC.write_text(f"{head}{BEGIN}\n{text.rstrip()}\n{END}{tail}", encoding="utf-8")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="+", default=list(vo.CASES), choices=vo.CASES)
    ap.add_argument("--orders", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--cache", type=Path, default=REPO / "build" / "validation")
    ap.add_argument("--reuse", action="store_true", help="use cached runs where present")
    ap.add_argument("--no-doc", action="store_true", help="print only; do not write the docs")
    ap.add_argument("--progress", action="store_true")
    args = ap.parse_args(argv)

    runs, refs = run_all(args.cases, args.orders, args.cache, args.reuse, args.progress)
    summaries, errors = [], {}
    for case in args.cases:
        errors[case] = {}
        for order in args.orders:
            errs = vo.compare(runs[case, order], refs[case])
            errors[case][order] = errs
            summaries.append(vo.summarise(runs[case, order], errs))
    text = vo.markdown_report(summaries, errors)
    print(vo.markdown_summary(summaries))
    (args.cache / "summary.json").write_text(
        json.dumps([vo.summary_dict(s) for s in summaries], indent=1), encoding="utf-8")
    if args.no_doc:
        return 0
    if "adan56" in args.cases:
        both = {f"vesselnet order {o}": runs["adan56", o] for o in args.orders}
        for q, name in (("P", "pressure"), ("Q", "flow")):
            out = vo.plot_sites(both, refs["adan56"], FIGS / f"validation_adan56_{name}.png",
                                quantity=q, title=f"ADAN56 mid-vessel {name}: vesselnet vs openBF "
                                f"1.x (cycle {refs['adan56'].cycles})")
            print(f"wrote {out}")
    small = [c for c in args.cases if c != "adan56"]
    for case in small:
        both = {f"vesselnet order {o}": runs[case, o] for o in args.orders}
        out = vo.plot_sites(both, refs[case], FIGS / f"validation_{case}.png", quantity="P",
                            sites=refs[case].vessels,
                            title=f"{case}: mid-vessel pressure, vesselnet vs openBF 1.x")
        print(f"wrote {out}")
    write_doc(text)
    print(f"wrote {DOC}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
