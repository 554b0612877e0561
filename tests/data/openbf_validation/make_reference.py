"""Write ``reference.npz``: vesselnet's short runs of the openBF single artery and bifurcation.

Used by ``tests/test_validation_openbf.py`` (regression test of the openBF validation).  Run
from the repository root after a deliberate change of the results (see ``README.md`` here)::

    python tests/data/openbf_validation/make_reference.py
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))

from vesselnet.validation import openbf as vo  # noqa: E402

#: (case, order, cycles) of the stored runs; the test runs the same.
RUNS = (("single-artery", 2, 2), ("bifurcation", 2, 2))


def main() -> int:
    arrays, meta = {}, {}
    for case, order, cycles in RUNS:
        run = vo.run_case(case, order, cycles=cycles)
        meta[case] = {"order": order, "cycles": cycles, "cfl": run.cfl, "limiter": run.limiter,
                      "vessels": list(run.vessels), "steps": run.stats.get("steps")}
        arrays[f"{case}/phase"] = run.phase
        for v in run.vessels:
            for q in ("P", "Q"):
                arrays[f"{case}/{v}/{q}"] = run.data[v][q]
    np.savez_compressed(HERE / "reference.npz", meta=np.array(json.dumps(meta)), **arrays)
    print(f"wrote {HERE / 'reference.npz'}: {json.dumps(meta)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
