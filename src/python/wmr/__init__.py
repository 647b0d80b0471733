"""wmr: a differential-drive robot tracking a trajectory with the Follow-the-Carrot controller,
on the ideal kinematic unicycle and the physics plants, from Python.

    import wmr
    scenario = wmr.load("scenarios/mixed.yaml", set={"controller.k_theta": -10})
    r = wmr.run(scenario, plants=("kinematic", "bullet"))
    r["bullet"]["e_l"]          # numpy array, one value per controller step
    r.summary["plants"]["bullet"]["rms_cross_track"]

Scenarios go through the same validator as the command line, with the same messages
(wmr.ScenarioError). Runs release the GIL, so threads run them on every core; Ctrl-C stops
them. See docs/python.md.
"""

import atexit
import concurrent.futures
import inspect
import json
import math
import numbers
import os
import re
import sys
import warnings
from collections.abc import Mapping

try:
    import numpy  # the native half needs it: imported first, as it must be
except ImportError as missing:
    raise ImportError(
        f"wmr needs numpy, which this Python ({sys.executable}) cannot import ({missing}); "
        "install it (Debian: apt-get install python3-numpy), or run wmr with the interpreter "
        "it was built for (usually /usr/bin/python3)") from missing


def _native_module_problem(missing):
    """Why `_wmr` did not load: built for another Python, or the loader's own reason."""
    import importlib.machinery
    here = os.path.dirname(os.path.abspath(__file__))
    built = [name for name in os.listdir(here) if name.startswith("_wmr.")]
    # The whole suffix must be one this Python loads: ".so" alone is one of them, and every
    # other Python's "_wmr.cpython-39-....so" ends with it too.
    ours = {"_wmr" + suffix for suffix in importlib.machinery.EXTENSION_SUFFIXES}
    if built and not any(name in ours for name in built):
        return (f"wmr's native module ({', '.join(built)}) was built for another Python than "
                f"this one ({sys.executable}, {sys.version.split()[0]}); use the interpreter it "
                "was built for (usually Debian's /usr/bin/python3), or rebuild with "
                "-DPython3_EXECUTABLE=<this python>")
    return f"wmr's native module does not load: {missing}"


try:
    from . import _wmr
except ImportError as missing:
    raise ImportError(_native_module_problem(missing)) from missing
from ._wmr import Path, PathPoint, PlantState, Reference, Twist
from .errors import ScenarioError
from .results import CompareResult, PlantResult, Result, SweepResult

__all__ = [
    "Path", "PathPoint", "PlantState", "Reference", "Twist", "ScenarioError", "Scenario", "Result", "PlantResult", "SweepResult",
    "CompareResult", "load", "run", "sweep", "compare", "plants", "controllers", "interrupt_mark",
    "__version__",
]

__version__ = _wmr.version

# Runs on daemon threads are stopped (SystemExit in them) and waited for before the
# interpreter shuts down: a thread caught inside a run by the shutdown could not unwind safely.
atexit.register(_wmr.stop_for_exit, 2.0)

_PLAIN_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def interrupt_mark():
    """A mark of the Ctrl-Cs so far, for runs that should stop for any Ctrl-C since: pass it as
    `interrupts_since` to wmr.run and wmr.compare on the threads of a pool of your own, so that
    a run a worker starts just after a Ctrl-C stops at once (wmr.sweep does so itself)."""
    return _wmr.interrupt_mark()


def plants():
    """The plants built into this wmr, in the order runs use them."""
    return _wmr.plants()


def controllers():
    """The built-in controllers (controller.type)."""
    return _wmr.controllers()


def _flow(value):
    """A Python value (or a numpy scalar or array) as one line of YAML (flow style)."""
    if isinstance(value, numpy.generic):
        return _flow(value.item())
    if isinstance(value, numpy.ndarray):
        return _flow(value.tolist())
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        number = float(value)
        if math.isnan(number):
            return ".nan"
        if math.isinf(number):
            return ".inf" if number > 0 else "-.inf"
        return repr(number)  # the shortest text that reads back as the same double
    if isinstance(value, (str, os.PathLike)):
        return json.dumps(os.fspath(value))  # a double-quoted YAML scalar
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{_key(k)}: {_flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_flow(item) for item in value) + "]"
    raise TypeError(f"a scenario cannot hold a {type(value).__name__}: {value!r}")


def _key(key):
    if not isinstance(key, str):
        raise TypeError(f"scenario keys are strings, not {type(key).__name__}: {key!r}")
    return key if _PLAIN_KEY.match(key) else json.dumps(key)


def _block(data, indent, lines):
    """`data` as block-style YAML, one key per line, so that messages name the key's line."""
    for key, value in data.items():
        pad = " " * indent
        if isinstance(value, Mapping) and value:
            lines.append(f"{pad}{_key(key)}:")
            _block(value, indent + 2, lines)
        else:
            lines.append(f"{pad}{_key(key)}: {_flow(value)}")


def _to_yaml(data):
    if not isinstance(data, Mapping):
        raise TypeError(f"a scenario is a mapping, not {type(data).__name__}")
    lines = []
    _block(data, 0, lines)
    return "\n".join(lines) + "\n"


def _overrides(assignments, origin="--set"):
    """`set={key: value}` as the command line's `--set key=value`, in order. A string value is
    YAML text, as on the command line; other values are written as YAML."""
    if assignments is None:
        return []
    if not isinstance(assignments, Mapping):
        raise TypeError("set: give a mapping {key: value}")
    return [(key, value if isinstance(value, str) else _flow(value), origin)
            for key, value in assignments.items()]


class Scenario:
    """A validated scenario: everything a run needs. Make one with wmr.load (a YAML file) or
    Scenario.from_dict; both go through the command line's validator."""

    def __init__(self, native):
        self._native = native

    @classmethod
    def from_dict(cls, data, set=None, display_name="dict.yaml", base_dir=None):
        """The scenario that `data` (as a scenario file would hold it) describes. Messages name
        `display_name` and the line of the key in the YAML that `data` is written as; relative
        paths in it (the robot's model, a samples CSV) resolve from `base_dir`, by default the
        working folder."""
        base = os.fspath(base_dir) if base_dir is not None else os.getcwd()
        return cls(_wmr.parse(_to_yaml(data), display_name, base, _overrides(set)))

    def with_set(self, set):
        """This scenario with more overrides, validated again."""
        return Scenario(self._native.with_overrides(_overrides(set)))

    name = property(lambda self: self._native.name, doc="the scenario's name")
    source = property(lambda self: self._native.source, doc="the file it was read from")
    duration = property(lambda self: self._native.duration, doc="[s]")
    dt = property(lambda self: self._native.dt, doc="the controller period [s]")
    controller = property(lambda self: self._native.controller, doc="the controller and gains")
    controller_type = property(lambda self: self._native.controller_type)
    overrides = property(lambda self: self._native.overrides, doc="(key, value, origin) each")

    @property
    def parameters(self):
        """Every parameter, as summary.json's `parameters` has them (defaults included)."""
        return json.loads(self._native.parameters_json())

    @property
    def robot(self):
        """The true r and b [m] (from the model) and what the controller believes of them."""
        return self._native.robot()

    @property
    def path(self):
        """The reference as a wmr.Path: the carrot at any time, the geometric path, the
        point of it nearest to a point (what a controller that takes `path` gets)."""
        return self._native.path()

    def resolved_yaml(self):
        """The whole scenario with every default spelled out (scenario.resolved.yaml), a physics
        step left to its default written as a comment."""
        return self._native.resolved_yaml()

    def __repr__(self):
        return f"<wmr.Scenario {self.name}: {self.duration:g} s at dt = {self.dt:g} s, " \
               f"{self.controller}>"


def load(path, set=None):
    """Reads and validates a scenario file, with `set={key: value}` as `--set key=value`.
    Raises wmr.ScenarioError with the command line's message."""
    return Scenario(_wmr.load(os.fspath(path), _overrides(set)))


def _scenario_of(scenario):
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return load(scenario)
    if isinstance(scenario, Mapping):
        return Scenario.from_dict(scenario)
    raise TypeError("scenario: give a wmr.Scenario, a file name or a dict")


def _plots_flag(plots):
    """`plots` as True or False; anything else (a format list, a string) is refused, since the
    formats are the scenario's plots.png, plots.pdf and plots.svg keys."""
    if isinstance(plots, bool) or type(plots).__name__ == "bool_":
        return bool(plots)
    raise TypeError(f"plots: True or False, not {plots!r}; the formats are the scenario's "
                    "plots.png, plots.pdf and plots.svg keys")


def _plant_words(plants):
    return [plants] if isinstance(plants, str) else list(plants)


def run(scenario, plants=("all",), controller=None, interrupts_since=None, out=None,
        plots=True):
    """Runs the scenario on each plant (names as `--plant` takes them: "kinematic", "bullet",
    "mujoco", "both", "all") and returns a wmr.Result.

    `controller` replaces the scenario's: a function fn(t, pose, reference) -> (omega_r,
    omega_l) [rad/s] (or a wmr.Twist), or an object with step(t, pose, reference) and
    optionally reset(). It is called once per controller period on every plant, with `pose`
    the tuple (x, y, theta) the robot measures and `reference` a wmr.Reference, and gets the
    same wheel limit, drive limits, logs and metrics as the built-in controllers. A function
    that also takes a keyword `path` gets the run's wmr.Path (the whole reference: samples at
    any time, the polyline, the nearest point), and one that takes `plant` a wmr.PlantState
    (the plant's own channels at this step: measured wheel speeds, slips, torques). An
    exception it raises ends the run and propagates.

    With `out` (a folder) the run also writes what `wmr run --out` writes there, through the
    same guarded output folder: the CSVs, summary.json, scenario.resolved.yaml, the plots
    unless `plots` is False (without gnuplot, a warning), and the frames when the scenario
    renders. Only a folder that wmr wrote is replaced; another is refused (wmr.ScenarioError)
    before the run.

    Ctrl-C stops the run with KeyboardInterrupt on any thread; `interrupts_since` (a
    wmr.interrupt_mark()) counts Ctrl-C from that mark instead of from the run's start."""
    scenario = _scenario_of(scenario)
    folder = None if out is None else os.fspath(out)
    plots = _plots_flag(plots)
    give_path, give_plant = _inputs_taken(controller)
    native = _wmr.run(scenario._native, _plant_words(plants), controller, interrupts_since,
                      folder, plots, give_path, give_plant)
    return Result(native, scenario)


def _inputs_taken(controller):
    """Whether a controller's function (its `step`, for an object) takes the keywords `path`
    and `plant`; one that takes **keywords gets both."""
    if controller is None:
        return False, False
    function = getattr(controller, "step", None)
    if not callable(function):
        function = controller
    try:
        parameters = inspect.signature(function).parameters.values()
    except (TypeError, ValueError):  # a builtin without a signature: today's three arguments
        return False, False
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters):
        return True, True
    named = {p.name for p in parameters
             if p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD,
                           inspect.Parameter.KEYWORD_ONLY)}
    return "path" in named, "plant" in named


def sweep(scenario, param, values, plants=("all",), controller=None, jobs=None, out=None,
          plots=True, executor=None):
    """One run per value of the key `param` (as `wmr sweep --param --values`). Returns a
    wmr.SweepResult of wmr.Result by value.

    The values are validated on `jobs` threads (default: one per core) and the runs follow on
    the same threads, each starting as soon as a thread has no value left to validate; one bad
    value raises with the command line's message (the first bad one in order) and no result.
    With a Python `controller` the runs take turns on the calling thread, since they share it.

    With `out` (a folder) the sweep also writes what `wmr sweep --out` writes there, through
    the same guarded output folder: each run's folder, sweep.csv, sweep.md,
    scenario.resolved.yaml and, unless `plots` is False, the plots.

    With `executor` (any concurrent.futures.Executor: a process pool, or a Dask cluster's
    `client.get_executor()`) the values are validated here, then each run is a task for the
    executor, which loads its scenario again where it runs; a `controller` then travels with
    each task (it must pickle). With `out`, every worker writes its run's folder into the
    staged output folder, which must be on a file system they all see; the folder is put in
    place when every run is back. On an error the tasks not started are cancelled and nothing
    is written; on Ctrl-C they are cancelled too, and with `out` the runs that finished are
    kept, as `wmr sweep` keeps them (a warning says so), unless the Ctrl-C came while the
    plots were drawn."""
    scenario = _scenario_of(scenario)
    plots = _plots_flag(plots)
    values = list(values)  # a numpy array or a generator, once
    texts = [value if isinstance(value, str) else _flow(value) for value in values]
    words = _plant_words(plants)
    threads = jobs or 0  # 0: one per core, as --jobs
    folder = None if out is None else os.fspath(out)
    inputs = _inputs_taken(controller)
    if executor is not None:
        runs = _sweep_on(executor, scenario, param, texts, words, threads, controller, inputs,
                         folder, plots)
    elif controller is None:
        # Every run counts Ctrl-C from here, so that one started after it stops at once.
        made = _wmr.sweep(scenario._native, param, texts, words, threads, _wmr.interrupt_mark(),
                          folder, bool(plots))
        runs = [(value, Result(run, Scenario(native))) for value, _, native, run in made]
    else:
        if folder is not None:
            raise TypeError("out: a sweep with a Python controller writes its folder through "
                            "an executor (executor=), or write each run with wmr.run(out=)")
        points = _wmr.sweep_points(scenario._native, param, texts, words)
        since = _wmr.interrupt_mark()
        runs = [(value, Result(_wmr.run(native, words, controller, since, None, True, *inputs),
                               Scenario(native)))
                for value, _, native in points]
    return SweepResult(param, dict(runs), zip(values, texts))


def _sweep_task(task, controller=None, inputs=(False, False)):
    """One run of an executor's sweep, where the executor runs it: (run, summary)."""
    return _wmr.sweep_task(task, controller, *inputs)


def _cancel_and_wait(futures):
    """Cancels the tasks not started and waits for those under way."""
    for future in futures:
        future.cancel()
    concurrent.futures.wait(futures)


def _abandon(plan, futures):
    """Cancels the tasks not started, waits for those under way (a second Ctrl-C stops the
    wait), and removes the staged output folder, so that no worker writes into it after."""
    try:
        _cancel_and_wait(futures)
    finally:
        plan.abandon()


def _keep_finished(plan, futures, count):
    """After a Ctrl-C: cancels the tasks not started, waits for those under way, and keeps the
    runs that finished, as `wmr sweep` does (sweep.csv marks the rest interrupted); a second
    Ctrl-C stops the wait and keeps nothing."""
    try:
        _cancel_and_wait(futures)
    except BaseException:
        plan.abandon()
        raise
    summaries = [None] * count
    for i, future in enumerate(futures):
        if future.done() and not future.cancelled() and future.exception() is None:
            summaries[i] = future.result()[1]
    note = plan.keep(summaries)
    if note:
        try:
            warnings.warn("wmr: interrupted: " + note)
        except Warning:
            # Warnings made errors (-W error): the KeyboardInterrupt still follows, and the
            # note is written where the user sees it.
            print("wmr: interrupted: " + note, file=sys.stderr)


def _sweep_on(executor, scenario, param, texts, words, threads, controller, inputs, folder,
              plots):
    """The runs of a sweep as tasks of `executor`; (value, Result) per value, in order."""
    plan = _wmr.SweepPlan(scenario._native, param, texts, words, threads, folder)
    points = plan.points()
    tasks = plan.tasks()
    futures = []
    made = [None] * len(tasks)
    errors = {}
    try:
        # Submitted inside the guard: a Ctrl-C or a refused submit (Dask pickles there) part
        # of the way cancels what went out before.
        for task in tasks:
            futures.append(executor.submit(_sweep_task, task, controller, inputs))
        index = {future: i for i, future in enumerate(futures)}
        for future in concurrent.futures.as_completed(futures):
            if future.cancelled():
                continue
            error = future.exception()
            if error is None:
                made[index[future]] = future.result()
                continue
            errors[index[future]] = error
            for other in futures:
                other.cancel()
    except KeyboardInterrupt:
        _keep_finished(plan, futures, len(tasks))
        raise
    except BaseException:
        _abandon(plan, futures)
        raise
    if not errors and any(run is None for run in made):
        # Cancelled by someone else (the executor shut down): no run of that value to give.
        lost = next(i for i, run in enumerate(made) if run is None)
        errors[lost] = concurrent.futures.CancelledError(
            f"the run of {param} = {points[lost][0]} was cancelled in the executor")
    if errors:
        _abandon(plan, futures)
        raise errors[min(errors)]
    problem = plan.finish([summary for _, summary in made], bool(plots))
    if problem:
        warnings.warn("wmr: " + problem)
    return [(value, Result(run, Scenario(native)))
            for (value, _, native), (run, _) in zip(points, made)]


def compare(scenario, controllers=None, plants=("all",), interrupts_since=None):
    """Runs the scenario once per built-in controller (default: all five) on each plant, as
    `wmr compare`. Returns a wmr.CompareResult. `interrupts_since` as for wmr.run."""
    scenario = _scenario_of(scenario)
    names = list(_wmr.controllers()) if controllers is None else _plant_words(controllers)
    return CompareResult(
        _wmr.compare(scenario._native, names, _plant_words(plants), interrupts_since))
