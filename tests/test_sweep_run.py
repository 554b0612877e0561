"""vesselnet sweep on a real (small) Dask LocalCluster: results, failures, resume, interrupts.

The members are the paper's suction case at 20 cells per vessel (112 steps each).
"""

import importlib
import importlib.util
import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import vesselnet
from vesselnet import ConfigError
from vesselnet.cli import main
from vesselnet.io.results import load_saved
from vesselnet.sweep.metrics import reduce_series, window

engine = importlib.import_module("vesselnet.sweep.engine")

ROOT = Path(__file__).resolve().parents[1]
SUCTION = (ROOT / "networks" / "paper" / "suction-w5000.yaml").as_posix()
RADIUS, VELOCITY = "vessels.proximal.catheter.radius", "vessels.proximal.catheter.velocity"
PROBES = [{"vessel": "distal", "position": 0.5}, {"vessel": "proximal", "position": 4.0}]
SMALL = {"vessels.proximal.cells": 20, "vessels.distal.cells": 20}
METRICS = {
    "min_p": {"vessel": "distal", "position": 0.5, "quantity": "p", "reduce": "min"},
    "mean_q": {"vessel": "proximal", "position": 4.0, "quantity": "Q", "reduce": "mean"},
    "q_late": {"vessel": "distal", "position": 0.5, "quantity": "Q_gross", "reduce": "integral",
               "over": [0.002, 0.005]},
}


def small_sweep(**kw):
    spec = {"network": SUCTION, "set": {**SMALL, "run.probes": PROBES},
            "parameters": {RADIUS: [0.05, 0.1], VELOCITY: {"range": [-7000, -1000],
                                                          "samples": 2}},
            "metrics": METRICS}
    spec.update(kw)
    return spec


@pytest.fixture(scope="module")
def client():
    from distributed import Client

    cluster = engine._local_cluster(2)
    with Client(cluster) as c:
        yield c
    cluster.close()


def _run_metrics(tmp_path, overrides, name):
    """The metrics of ``vesselnet run --set ...`` from its saved results."""
    out = tmp_path / name
    args = ["run", SUCTION, "-o", str(out), "--no-plots", "--no-progress", "--npz"]
    for k, v in overrides.items():
        args += ["--set", f"{k}={json.dumps(v)}"]
    assert main(args) == 0
    saved = load_saved(out)
    t_end = float(saved["times"][-1])
    values = {}
    for key, m in METRICS.items():
        pr = saved["probes"][(m["vessel"], m["position"])]
        mask = window(pr["t"], tuple(m["over"]) if "over" in m else "all", t_end, None)
        values[key] = reduce_series(pr["t"], pr[m["quantity"]], m["reduce"], mask)
    return values


def test_member_metrics_equal_vesselnet_run_bit_for_bit(client, tmp_path):
    frame = vesselnet.sweep(small_sweep(), client=client, output=tmp_path / "sw")
    assert list(frame.columns) == ["member", RADIUS, VELOCITY, "status", "error", *METRICS,
                                   "wall_time"]
    assert list(frame["status"]) == ["ok"] * 4 and list(frame["member"]) == [0, 1, 2, 3]
    csv = pd.read_csv(tmp_path / "sw" / "summary.csv")
    members = json.loads((tmp_path / "sw" / "sweep.json").read_text())["spec"]["members"]
    for m in (0, 3):
        row = frame.iloc[m]
        overrides = {**SMALL, "run.probes": PROBES, **members[m]}
        expected = _run_metrics(tmp_path, overrides, f"run{m}")
        for key in METRICS:
            assert row[key] == expected[key], key            # bit for bit
            assert csv.loc[m, key] == expected[key], key     # and through the CSV
    # the metrics differ between members (they are not all the same number)
    assert len(set(frame["min_p"])) == 4
    info = json.loads((tmp_path / "sw" / "sweep.json").read_text())
    assert info["status"] == "complete" and info["ok"] == 4
    assert info["spec"]["members"][3] == {RADIUS: 0.1, VELOCITY: -1000}
    assert {"vesselnet", "numpy", "numba", "dask"} <= set(info["versions"])
    # the workers load the kernels from the disk cache: at most one (the warm-up's) compiles
    kernels = info["kernels"]
    assert len(kernels) == 2 and sum(s["compiled"] > 0 for s in kernels.values()) <= 1
    assert all(s["loaded"] + s["compiled"] > 0 for s in kernels.values())


def test_local_workers_are_quiet_and_the_cpu_is_accounted(client, tmp_path):
    import dask

    # the local cluster's workers run with WORKER_CONFIG: no stack sampling for the profile
    config = client.run(lambda: {k: dask.config.get(k) for k in engine.WORKER_CONFIG})
    assert list(config.values()) == [engine.WORKER_CONFIG] * 2
    callbacks = client.run(lambda dask_worker: sorted(dask_worker.periodic_callbacks))
    assert all("profile" not in c and "heartbeat" in c for c in callbacks.values())
    vesselnet.sweep(small_sweep(), client=client, output=tmp_path / "sw")
    rows = engine.read_journal(tmp_path / "sw")
    for r in rows.values():  # the member's own thread: never more CPU than wall time
        assert 0 < r["simulate_cpu_time"] <= r["cpu_time"] <= r["wall_time"] + 1e-3
    cpu = json.loads((tmp_path / "sw" / "sweep.json").read_text())["cpu"]
    assert cpu["members"] == pytest.approx(sum(r["cpu_time"] for r in rows.values()))
    # the worker processes did the members' work and a little more (Dask's own threads)
    assert len(cpu["workers"]) == 2 and sum(cpu["workers"].values()) >= cpu["members"] > 0
    assert cpu["client"] >= 0


def test_failing_members_are_rows_and_the_others_go_on(client, tmp_path):
    spec = small_sweep(parameters={RADIUS: [0.1, 0.6, 0.05]},
                       set={**SMALL, "run.probes": PROBES, "vessels.distal.length": 5.0})
    # member 1: the catheter does not fit (an invalid value); member 3: a numerical failure
    spec["parameters"] = {RADIUS: [0.1, 0.6, 0.05, 0.1], VELOCITY: [-1000, -1000, -1000, -9e6]}
    spec["design"] = "zip"
    frame = vesselnet.sweep(spec, client=client, output=tmp_path / "sw")
    assert list(frame["status"]) == ["ok", "failed", "ok", "failed"]
    assert "does not fit into the vessel" in frame.loc[1, "error"]
    assert "override vessels.proximal.catheter.radius" in frame.loc[1, "error"]
    assert frame.loc[3, "error"].startswith("simulation failed:")
    assert math.isnan(frame.loc[1, "min_p"]) and not math.isnan(frame.loc[2, "min_p"])
    assert frame.loc[0, "error"] == ""


def test_a_worker_that_dies_is_retried_once_then_reported(client, tmp_path, monkeypatch):
    import sweep_helpers

    monkeypatch.setattr(engine, "_RUNNER", sweep_helpers.dying_worker)
    frame = vesselnet.sweep(small_sweep(), client=client, output=tmp_path / "sw")
    assert list(frame["status"]) == ["ok", "failed", "ok", "ok"]
    assert "died, and again on the retry" in frame.loc[1, "error"]
    assert "KilledWorker" in frame.loc[1, "error"]


def test_resume_runs_only_the_missing_members(client, tmp_path):
    out = tmp_path / "sw"
    full = vesselnet.sweep(small_sweep(), client=client, output=out)
    journal = (out / "journal.jsonl").read_text().splitlines()
    kept = [json.loads(line) for line in journal[:2]]
    # as if killed: two rows in the journal, the last line cut in the middle
    (out / "journal.jsonl").write_text("\n".join(journal[:2]) + "\n" + journal[2][:20])
    (out / "summary.csv").unlink()
    resumed = vesselnet.sweep(small_sweep(), client=client, output=out, resume=True)
    pd.testing.assert_frame_equal(resumed.drop(columns="wall_time"),
                                  full.drop(columns="wall_time"))
    for row in kept:  # the kept rows were not run again
        assert resumed.loc[row["member"], "wall_time"] == row["wall_time"]
    with pytest.raises(ConfigError, match="already holds a sweep"):
        vesselnet.sweep(small_sweep(), client=client, output=out)
    with pytest.raises(ConfigError, match="holds another sweep"):
        vesselnet.sweep(small_sweep(parameters={RADIUS: [0.07]}), client=client, output=out,
                        resume=True)


def test_save_full_writes_each_members_results(client, tmp_path):
    out = tmp_path / "sw"
    # through the scheduler's address, as --scheduler does
    frame = vesselnet.sweep(small_sweep(save="full", parameters={RADIUS: [0.05, 0.1]}),
                            scheduler=client.scheduler.address, output=out)
    assert len(client.scheduler_info()["workers"]) == 2  # the cluster is not closed
    assert list(frame["status"]) == ["ok", "ok"]
    for m in ("0000", "0001"):
        saved = load_saved(out / "members" / m)
        assert saved["meta"]["network"]["name"] == "suction-w5000"
    pr = load_saved(out / "members" / "0001")["probes"][("distal", 0.5)]
    assert frame.loc[1, "min_p"] == float(np.min(pr["p"]))


def _interrupt_after(cmd, journal, rows, sig):
    """Run ``cmd``, send ``sig`` once the journal has ``rows`` rows; return (code, stderr)."""
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and proc.poll() is None:
        if journal.exists() and len(journal.read_text().splitlines()) >= rows:
            break
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    return proc.returncode, err


def test_ctrl_c_and_sigterm_write_the_summary_and_resume_finishes(client, tmp_path):
    spec = tmp_path / "sweep.yaml"
    # 10 members of about half a second each, interrupted after the first rows are in
    spec.write_text(f"""\
network: {SUCTION}
set: {{run.t_end: 0.02, vessels.proximal.cells: 100}}
parameters:
  {VELOCITY}: {{range: [-6000, -1000], samples: 10}}
metrics:
  min_p: {{vessel: distal, position: 0.5, reduce: min}}
""")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "vesselnet", "sweep", str(spec), "-o", str(out),
           "--workers", "1", "--no-progress", "--set", "vessels.distal.cells=100"]
    journal = out / "journal.jsonl"
    code, err = _interrupt_after(cmd, journal, 2, signal.SIGINT)
    assert code == 130, err
    summary = pd.read_csv(out / "summary.csv", dtype={"error": str}, keep_default_na=False)
    first = len(summary)
    assert 2 <= first < 10 and set(summary["status"]) == {"ok"}, err
    assert "interrupted:" in err and "--resume" in err
    info = json.loads((out / "sweep.json").read_text())
    assert info["status"] == "interrupted" and info["done"] == first
    assert info["spec"]["set"]["vessels.distal.cells"] == 100  # --set after set:
    # a batch system's SIGTERM stops it the same way
    code, err = _interrupt_after(cmd + ["--resume"], journal, first + 1, signal.SIGTERM)
    assert code == 143, err
    assert f"resuming: {first} of 10 members done" in err
    second = len(pd.read_csv(out / "summary.csv"))
    assert first < second < 10, err
    # and the rest, from Python on the tests' cluster (the same sweep: the same --set)
    with pytest.raises(ConfigError, match="holds another sweep"):
        vesselnet.sweep(spec, client=client, output=out, resume=True)
    final = vesselnet.sweep(spec, client=client, output=out, resume=True,
                            overrides={"vessels.distal.cells": 100})
    assert list(final["member"]) == list(range(10)) and set(final["status"]) == {"ok"}
    assert pd.read_csv(out / "summary.csv")["min_p"].tolist() == final["min_p"].tolist()
    kept = final.set_index("member").loc[summary["member"]].reset_index()
    pd.testing.assert_frame_equal(kept.drop(columns="wall_time"),
                                  summary.drop(columns="wall_time"),
                                  check_dtype=False)
    assert final["min_p"].is_monotonic_increasing  # weaker suction, smaller pressure drop


def test_the_worked_study_runs_and_plots(client, tmp_path):
    spec = importlib.util.spec_from_file_location("sweep_study", ROOT / "examples" / "sweep_study.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    path = mod.main(out_dir=tmp_path, argv=["-o", str(tmp_path), "--samples", "8", "--cells", "10"],
                    client=client)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
