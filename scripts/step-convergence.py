#!/usr/bin/env python3
"""How far each physics engine's default step is from a step ten times finer.

Runs a scenario (the mixed path by default) on Bullet and MuJoCo for every pair of wheel
effort and friction given, once at the steps the scenario resolves to and once at a tenth of
them, and prints each engine's RMS position gap between the two runs, with the two fine runs'
gap to each other. `wmr run --check-steps` checks one run at half its step; this is the wider
survey behind docs/physics.md's table.

    scripts/step-convergence.py --wmr build/release/src/wmr --efforts 0.5,1,2,5 \\
        --frictions 0.3,0.6,0.9,1.2

Every run writes into a fresh temporary folder, removed at the end. Only the Python standard
library is needed.
"""

import argparse
import csv
import itertools
import math
import pathlib
import re
import subprocess
import sys
import tempfile


def run(wmr, scenario, out, settings):
    args = [wmr, "run", scenario, "--plant", "bullet,mujoco", "--no-plots", "-q", "--out", out]
    for key, value in settings.items():
        args += ["--set", f"{key}={value}"]
    done = subprocess.run(args, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"step-convergence: wmr failed ({done.returncode}): {done.stderr.strip()}")


def resolved_steps(out):
    """The physics.dt and mujoco.timestep [s] a run used, from its resolved scenario."""
    text = (pathlib.Path(out) / "scenario.resolved.yaml").read_text()
    steps = []
    for section, key in (("physics", "dt"), ("mujoco", "timestep")):
        found = re.search(rf"^{section}:\n(?:  .*\n)*?  {key}: ([0-9.eE+-]+)", text, re.M)
        if not found:
            sys.exit(f"step-convergence: no {section}.{key} in {out}/scenario.resolved.yaml")
        steps.append(float(found.group(1)))
    return steps


def positions(csv_path):
    with open(csv_path, newline="") as f:
        return [(float(row["x"]), float(row["y"])) for row in csv.DictReader(f)]


def rms_gap(a, b):
    """RMS distance [m] between two logs' positions, row by row over the rows both have."""
    pa, pb = positions(a), positions(b)
    n = min(len(pa), len(pb))
    return math.sqrt(sum((pa[i][0] - pb[i][0]) ** 2 + (pa[i][1] - pb[i][1]) ** 2
                         for i in range(n)) / n)


def numbers(text):
    return [float(x) for x in text.split(",") if x]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--wmr", default="build/release/src/wmr", help="the wmr program")
    parser.add_argument("--scenario", default="scenarios/mixed.yaml")
    parser.add_argument("--efforts", type=numbers, default=[0.5, 1, 2, 5], help="[N m]")
    parser.add_argument("--frictions", type=numbers, default=[0.3, 0.6, 0.9, 1.2])
    args = parser.parse_args()
    print("| effort [N m] | friction | Bullet step [ms] | Bullet off 1/10 [mm] "
          "| MuJoCo step [ms] | MuJoCo off 1/10 [mm] | fine runs apart [mm] |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory(prefix="wmr-steps-") as tmp:
        for effort, friction in itertools.product(args.efforts, args.frictions):
            settings = {"physics.wheel_effort": repr(effort), "physics.friction": repr(friction)}
            default = f"{tmp}/default_{effort}_{friction}"
            run(args.wmr, args.scenario, default, settings)
            bullet_step, mujoco_step = resolved_steps(default)
            fine = f"{tmp}/fine_{effort}_{friction}"
            run(args.wmr, args.scenario, fine,
                dict(settings, **{"physics.dt": repr(bullet_step / 10),
                                  "mujoco.timestep": repr(mujoco_step / 10)}))
            gaps = [rms_gap(f"{default}/{e}.csv", f"{fine}/{e}.csv") for e in ("bullet", "mujoco")]
            apart = rms_gap(f"{fine}/bullet.csv", f"{fine}/mujoco.csv")
            print(f"| {effort:g} | {friction:g} | {bullet_step * 1e3:.3f} | {gaps[0] * 1e3:.2f} "
                  f"| {mujoco_step * 1e3:.3f} | {gaps[1] * 1e3:.2f} | {apart * 1e3:.2f} |",
                  flush=True)


if __name__ == "__main__":
    main()
