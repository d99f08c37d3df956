"""Speed-up of a parameter study on a Dask local cluster: the 16 cases of examples/seed/tip_mass_study.toml (the
paper's example, 3 s simulated each, with stress, deflection and fatigue collected) run with 1 and with 2 worker
processes. The time counted is from submitting the cases to the table being written (the study figures, drawn
once afterwards in the client, are left out); the cluster's start-up is reported apart.

Run: python benches/sweep_speedup.py [--workers 1 2]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from flexmbd.study.study import load_study
from flexmbd.study.sweep import dask_client, run_study

STUDY = Path(__file__).resolve().parents[1] / "examples" / "seed" / "tip_mass_study.toml"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    args = p.parse_args()
    study = load_study(STUDY)
    print(f"{len(study.cases)} cases of {STUDY.name}")
    print(f"{'workers':>7} {'start-up [s]':>12} {'study [s]':>10} {'per case [s]':>12} {'speed-up':>8}")
    base = None
    for n in args.workers:
        start = time.perf_counter()
        with dask_client(None, n) as client, tempfile.TemporaryDirectory() as out:
            client.wait_for_workers(n)
            ready = time.perf_counter()
            run_study(study, out, scheduler=client.scheduler.address, figures=False)
            wall = time.perf_counter() - ready
        base = base or wall
        print(f"{n:>7} {ready - start:>12.2f} {wall:>10.2f} {wall / len(study.cases):>12.3f} {base / wall:>8.2f}")


if __name__ == "__main__":
    main()
