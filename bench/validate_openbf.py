"""Validate vesselnet against openBF 1.x's own results and write ``docs/validation.md``.

Runs the five openBF cases (``networks/openbf/``: single-artery, bifurcation,
conjunction, aspirator, adan56) at orders 1 and 2 for as many cycles as openBF
ran, compares the last cycle at mid-vessel with openBF's ``.last`` files
(:mod:`vesselnet.validation.openbf`, Boileau et al.'s metrics), and writes the
tables between the markers of ``docs/validation.md`` and the figures
``docs/figures/validation_*.png``.  Each run is cached as
``<cache>/<case>_o<order>.npz``; ``--reuse`` takes cached runs instead of
running again (to re-render the report).

Order 2 runs with :data:`vesselnet.validation.openbf.ORDER2` (minmod, cfl 0.5), the
validated setting.  ``--limiter``/``--cfl``/``--refine`` run a variant instead (a study: cached
under its own name, printed, never written to the docs); ``--self-convergence K`` also runs
each case on K times openBF's cells and prints the distance of the run from that refined run
and the refined run's distance from openBF (``docs/validation.md``, findings 1-2; printed only).

Usage::

    python bench/validate_openbf.py                     # everything (ADAN56: minutes)
    python bench/validate_openbf.py --cases single-artery bifurcation --orders 2
    python bench/validate_openbf.py --reuse             # re-render from the cache
    python bench/validate_openbf.py --cases single-artery --orders 2 --limiter mc-smooth --cfl 0.7
    python bench/validate_openbf.py --cases single-artery --self-convergence 4
    python bench/validate_openbf.py --relaxation local  # face-local speeds (docs/orders.md)

The reference data are found as ``$VESSELNET_REFERENCE_DATA`` or
the repository's ``reference-data/``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(REPO))

from vesselnet.validation import openbf as vo  # noqa: E402

DOC = REPO / "docs" / "validation.md"
FIGS = REPO / "docs" / "figures"
BEGIN, END = "<!-- BEGIN GENERATED: bench/validate_openbf.py -->", \
    "<!-- END GENERATED: bench/validate_openbf.py -->"


def cache_name(case, order, limiter=None, cfl=None, refine=1, stepping=None, relaxation=None):
    """``<case>_o<order>`` for the validated setting, with ``_<stepping>_<limiter>_cfl<cfl>_x<refine>``
    (and ``_<relaxation>``)
    for a variant."""
    name = f"{case}_o{order}"
    if order != 1 and stepping is not None:
        name += f"_{stepping}"
    if order != 1 and limiter is not None:
        name += f"_{limiter}"
    if cfl is not None:
        name += f"_cfl{cfl:g}"
    if refine != 1:
        name += f"_x{refine}"
    if relaxation is not None:
        name += f"_{relaxation}"
    return name + ".npz"


def run_all(cases, orders, cache: Path, reuse: bool, progress: bool, *, limiter=None, cfl=None,
            refine=1, refs=None, stepping=None, relaxation=None):
    runs, refs = {}, dict(refs or {})
    for case in cases:
        if case not in refs:
            refs[case] = vo.load_reference(case)
        for order in orders:
            path = cache / cache_name(case, order, limiter, cfl, refine, stepping, relaxation)
            if reuse and path.exists():
                runs[case, order] = vo.CaseRun.load(path)
                print(f"{case:14s} order {order}: cached ({path})", flush=True)
                continue
            t0 = time.perf_counter()
            run = vo.run_case(case, order, cfl=cfl, limiter=limiter, refine=refine,
                              ref=refs[case], progress=progress, stepping=stepping,
                              relaxation=relaxation)
            run.save(path)
            runs[case, order] = run
            print(f"{case:14s} order {order}: {run.cycles} cycles, {run.stats.get('steps', 0):.0f} "
                  f"steps, {time.perf_counter() - t0:.1f} s", flush=True)
    return runs, refs


def _worst(case, errs):
    metric = "p_max_pulse" if case in vo.PULSE_CASES else "p_max"
    values = [getattr(e, metric) for e in errs]
    return 100 * max(values), 100 * float(np.median(values))


def self_convergence(runs, fine, refs):
    """Print, per case and order: run vs openBF, run vs refined run, refined run vs openBF."""
    print("\n| case | order | metric | coarse vs openBF: worst (median) [%] | coarse vs fine | "
          "fine vs openBF |\n|---|---|---|---|---|---|")
    for (case, order), run in runs.items():
        ref, f = refs[case], fine[case, order]
        metric = "max\\|Δp\\|/pulse" if case in vo.PULSE_CASES else "E_P^max"
        cells = [_worst(case, vo.compare(run, ref)),
                 _worst(case, vo.compare(run, vo.as_reference(f, ref))),
                 _worst(case, vo.compare(f, ref))]
        print(f"| {case} | {order} | {metric} | "
              + " | ".join(f"{w:.3f} ({m:.3f})" for w, m in cells) + " |")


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
    ap.add_argument("--limiter", choices=("minmod", "mc", "mc-smooth"),
                    help="study: order-2 limiter instead of ORDER2's (implies --no-doc)")
    ap.add_argument("--cfl", type=float,
                    help="study: Courant number instead of the validated one (implies --no-doc)")
    ap.add_argument("--stepping", choices=("heun", "hancock"),
                    help="study: order-2 time stepping (hancock at CFL 0.9 unless --cfl; "
                         "implies --no-doc)")
    ap.add_argument("--relaxation", choices=("global", "local"),
                    help="study: solver.relaxation instead of the network's (implies --no-doc)")
    ap.add_argument("--refine", type=int, default=1,
                    help="study: run on this many times openBF's cells (implies --no-doc)")
    ap.add_argument("--self-convergence", type=int, metavar="K", default=0,
                    help="also run on K times the cells and print the self-convergence table "
                         "(implies --no-doc)")
    args = ap.parse_args(argv)
    variant = (args.limiter is not None or args.cfl is not None or args.refine != 1
               or args.stepping is not None or args.relaxation is not None)
    args.no_doc |= variant or args.self_convergence > 1

    runs, refs = run_all(args.cases, args.orders, args.cache, args.reuse, args.progress,
                         limiter=args.limiter, cfl=args.cfl, refine=args.refine,
                         stepping=args.stepping, relaxation=args.relaxation)
    summaries, errors = [], {}
    for case in args.cases:
        errors[case] = {}
        for order in args.orders:
            errs = vo.compare(runs[case, order], refs[case])
            errors[case][order] = errs
            summaries.append(vo.summarise(runs[case, order], errs))
    text = vo.markdown_report(summaries, errors)
    print(vo.markdown_summary(summaries))
    if args.self_convergence > 1:
        fine, _ = run_all(args.cases, args.orders, args.cache, args.reuse, args.progress,
                          limiter=args.limiter, cfl=args.cfl,
                          refine=args.refine * args.self_convergence, refs=refs)
        self_convergence(runs, fine, refs)
    if variant:
        return 0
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
