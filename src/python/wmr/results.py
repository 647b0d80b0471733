"""What wmr.run, wmr.sweep and wmr.compare return."""

import json
import numbers
from collections.abc import Mapping

import numpy


def _pandas():
    try:
        import pandas
    except ImportError as missing:
        raise ImportError("to_pandas() needs pandas (Debian: python3-pandas)") from missing
    return pandas


def _stacked(column, parts):
    """One DataFrame of the `to_pandas()` frames of `parts` (a name -> part mapping), each
    with its name in a first column called `column`."""
    pandas = _pandas()
    frames = []
    for name, part in parts.items():
        frame = part.to_pandas()
        frame.insert(0, column, name)
        frames.append(frame)
    return pandas.concat(frames, ignore_index=True)


class PlantResult(Mapping):
    """One plant's log: numpy arrays by the CSV's column names (`r["kinematic"]["e_l"]`).

    The arrays hold the very doubles that `wmr run` writes to `<plant>.csv`. `failure` says why
    the run stopped early, or is None; `summary` is this plant's part of summary.json.
    """

    def __init__(self, native, summary):
        self.name = native["name"]
        self.engine = native["engine"]
        self.failure = native["failure"]
        self._columns = native["columns"]
        self.summary = summary

    @property
    def columns(self):
        """The column names, in the CSV's order."""
        return list(self._columns)

    def __getitem__(self, column):
        return self._columns[column]

    def __iter__(self):
        return iter(self._columns)

    def __len__(self):
        return len(self._columns)

    def __repr__(self):
        rows = len(self._columns["t"])
        failed = f", failed: {self.failure}" if self.failure else ""
        return f"<wmr.PlantResult {self.name}: {rows} rows{failed}>"

    def to_pandas(self):
        """The log as a pandas DataFrame (needs pandas)."""
        return _pandas().DataFrame(dict(self._columns))


class Result(Mapping):
    """A scenario's run on its plants, by plant name (`r["bullet"]`).

    `summary` is summary.json as a dict; `gaps` holds the gap of every pair of plants by
    (a, b), each a dict of arrays `t`, `position` [m] and `heading` [rad] (the columns of
    comparison_<a>_<b>.csv); `gap` is the first pair's, or None with one plant.
    """

    def __init__(self, native, scenario=None):
        self.scenario = scenario
        self.summary = json.loads(native["summary_json"])
        self._plants = {
            plant["name"]: PlantResult(plant, self.summary["plants"][plant["name"]])
            for plant in native["plants"]
        }
        self.gaps = {
            (gap["a"], gap["b"]): {key: gap[key] for key in ("t", "position", "heading")}
            for gap in native["gaps"]
        }

    @property
    def gap(self):
        return next(iter(self.gaps.values()), None)

    @property
    def failed(self):
        """Whether any plant's run stopped early on a fault."""
        return any(plant.failure for plant in self._plants.values())

    def __getitem__(self, plant):
        return self._plants[plant]

    def __iter__(self):
        return iter(self._plants)

    def __len__(self):
        return len(self._plants)

    def __repr__(self):
        return f"<wmr.Result {self.summary['scenario']}: {', '.join(self._plants)}>"

    def to_pandas(self):
        """Every plant's log in one DataFrame, with a `plant` column (needs pandas)."""
        return _stacked("plant", self._plants)


def _plain(value):
    """numpy's scalars and arrays as Python's numbers and lists, so that they compare."""
    if isinstance(value, numpy.generic):
        return value.item()
    if isinstance(value, numpy.ndarray):
        return value.tolist()
    return value


def _number(value):
    """The value as a float if it is a real number (not a bool), else None."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return float(value)
    return None


class SweepResult(Mapping):
    """A sweep's runs by value, in the values' order. Iterating gives each value's text, as the
    command line's folders name it ("-1"); a lookup takes that text, the value as it was given
    (-1, a numpy scalar or array), or any number equal to it (sweep[-1.0] for "-1")."""

    def __init__(self, param, runs, given=()):
        self.param = param
        self._runs = runs
        self._given = list(given)  # (the value as given, its text)

    def __getitem__(self, value):
        if isinstance(value, str):
            return self._runs[value]
        wanted = _plain(value)
        number = _number(wanted)
        for given, text in self._given:
            if _plain(given) == wanted:
                return self._runs[text]
        if number is not None:
            for text in self._runs:
                try:
                    if float(text) == number:
                        return self._runs[text]
                except ValueError:
                    continue
        raise KeyError(value)

    def __iter__(self):
        return iter(self._runs)

    def __len__(self):
        return len(self._runs)

    def __repr__(self):
        return f"<wmr.SweepResult {self.param}: {', '.join(self._runs)}>"

    def to_pandas(self):
        """Every run's logs in one DataFrame, with the value and plant as columns."""
        return _stacked(self.param, self._runs)


class CompareResult(Mapping):
    """A comparison's runs by controller, and its table (`rows`, as compare.csv has them;
    `csv` and `markdown` are compare.csv's and compare.md's text)."""

    def __init__(self, native):
        self._runs = {controller: Result(run) for controller, run in native["runs"]}
        self.rows = native["rows"]
        self.csv = native["csv"]
        self.markdown = native["markdown"]

    def __getitem__(self, controller):
        return self._runs[controller]

    def __iter__(self):
        return iter(self._runs)

    def __len__(self):
        return len(self._runs)

    def __repr__(self):
        return f"<wmr.CompareResult {', '.join(self._runs)}>"

    def to_pandas(self):
        """The table as a DataFrame (needs pandas)."""
        return _pandas().DataFrame(self.rows)
