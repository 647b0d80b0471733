#!/usr/bin/env python3
"""How wmr.sweep scales from one thread to two, measured side by side in one process.

Sweeps controller.k_theta over scenarios/mixed.yaml (40 s, 801 controller steps) with
jobs=1 and jobs=2 in turn, --repeat times each, and prints the best time of each and their
ratio (the speed-up of the second thread):

  kinematic       200 values on the ideal plant, where a run costs about as much as
                  validating its value, so that validation and result conversion show most
  kinematic, out  the same, also written to a fresh output folder (out=), as `wmr sweep
                  --out` writes it (without plots): 200 run folders, 51 MB
  bullet          --physics-values values on the Bullet robot, where the runs dominate

Both sweeps return every run's logs as numpy arrays, as a user's sweep does. The ratio is the
figure to read: the machines these run on are shared, so absolute times wander.

Usage, from the repository with the module built:
  PYTHONPATH=build/release/python /usr/bin/python3 bench/python_sweep.py [--repeat N]
"""

import argparse
import itertools
import pathlib
import shutil
import tempfile
import time

import numpy

import wmr

ROOT = pathlib.Path(__file__).resolve().parents[1]


def best_times(sweeps, repeat):
    """The fastest of `repeat` calls of each sweep [s], taken in turn so that a quiet or busy
    minute of a shared machine falls on all of them alike."""
    best = [float("inf")] * len(sweeps)
    for _ in range(repeat):
        for i, sweep in enumerate(sweeps):
            start = time.perf_counter()
            sweep()
            best[i] = min(best[i], time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--physics-values", type=int, default=8)
    args = parser.parse_args()
    scenario = wmr.load(ROOT / "scenarios" / "mixed.yaml")
    kinematic = numpy.linspace(-5.0, -30.0, 200)
    cases = [("kinematic", "kinematic", kinematic, False), ("kinematic, out", "kinematic",
                                                             kinematic, True)]
    if "bullet" in wmr.plants():
        physics = numpy.linspace(-5.0, -30.0, args.physics_values)
        cases.append(("bullet", "bullet", physics, False))
    folders = tempfile.mkdtemp(prefix="wmr-bench-")
    fresh = itertools.count()
    print("| sweep | values | jobs=1 | jobs=2 | speed-up |")
    print("| --- | --- | --- | --- | --- |")
    try:
        for name, plant, values, written in cases:
            def on(jobs, plant=plant, values=values, written=written):
                def sweep():
                    # A fresh folder each time: replacing one would add its check and removal.
                    out = pathlib.Path(folders) / str(next(fresh)) if written else None
                    wmr.sweep(scenario, "controller.k_theta", values, plants=plant, jobs=jobs,
                              out=out, plots=False)
                return sweep
            one, two = best_times([on(1), on(2)], args.repeat)
            print(f"| {name} | {len(values)} | {one:.3f} s | {two:.3f} s | {one / two:.2f}x |")
    finally:
        shutil.rmtree(folders)

if __name__ == "__main__":
    main()
