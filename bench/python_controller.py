#!/usr/bin/env python3
"""The per-step cost of a controller written in Python against the built-in one.

Runs scenarios/mixed.yaml (40 s, 801 controller steps) on the kinematic plant, where the loop
costs least and a controller's cost shows most, in one process, each way:

  built-in       the paper's controller in C++ (controller.type: carrot_iol)
  python-noop    a Python function that returns (0, 0): the price of the call itself
  python-carrot  the paper's law in Python (examples/carrot_law.py), returning a wmr.Twist

and prints the best of --repeat runs of each: the whole run (loop, metrics, summary and numpy
arrays, which every kind pays alike), its ratio to the built-in run, and the extra cost per
step over the built-in controller. (Longer runs do not help to isolate the step: the
cross-track metric grows faster than the run.)

Usage, from the repository with the module built:
  PYTHONPATH=build/release/python /usr/bin/python3 bench/python_controller.py [--repeat N]
"""

import argparse
import pathlib
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))

import wmr  # noqa: E402
from carrot_law import CarrotLaw  # noqa: E402


def best_time(run, repeat):
    """The fastest of `repeat` calls [s]: the least disturbed by a shared machine."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=30, help="runs of each kind (default 30)")
    args = parser.parse_args()
    scenario = wmr.load(ROOT / "scenarios" / "mixed.yaml")
    steps = round(scenario.duration / scenario.dt) + 1
    law = CarrotLaw(scenario)
    kinds = {
        "built-in": lambda: wmr.run(scenario, plants="kinematic"),
        "python-noop": lambda: wmr.run(scenario, plants="kinematic",
                                       controller=lambda t, pose, reference: (0.0, 0.0)),
        "python-carrot": lambda: wmr.run(scenario, plants="kinematic", controller=law),
    }
    times = {name: best_time(run, args.repeat) for name, run in kinds.items()}
    base = times["built-in"]
    print(f"scenarios/mixed.yaml on the kinematic plant, {steps} steps, best of {args.repeat}:")
    for name, seconds in times.items():
        extra_us = (seconds - base) / steps * 1e6
        print(f"{name:14} {seconds * 1e3:6.3f} ms per run  {seconds / base:5.2f}x built-in  "
              f"{extra_us:+6.2f} us per step")


if __name__ == "__main__":
    main()
