# SPDX-License-Identifier: GPL-3.0-or-later
"""The looping-pendulum harness from Python, on liblp (the library `lp` runs on).

    import looping_pendulum as lp
    red = lp.run("reduced", preset="corrected")
    chain = lp.run("multibody")
    red["heavy_y"]                  # a numpy array, SI units
    red.summary["arrest_drop"]      # the --json summary as a dict
    lp.compare(red, chain)          # the lp compare --json report as a dict

Scenarios are built exactly as the CLI builds them: the built-in base (the
published script; the report's experiment for the multibody model and the
corrected preset) unless `scenario` names a file, then the file, the preset,
and `set` in order, so `run("reduced", set={"bobs.M": 0.05})` is
`lp reduced --set bobs.M=0.05`. Bad input raises BadInput and a failed
simulation SimulationFailed, each with the CLI's message. The numbers are
the CLI's (the same code), and Result.write_csv writes the bytes that
`lp ... --out` writes. Runs release the GIL: threads run models side by side.
"""
import ctypes
import json
import math
import os

import numpy as np

from . import _lib

__all__ = ["run", "compare", "sweep", "keys", "data_path", "load", "load_nodes", "fit", "sensitivity",
           "uncertainty", "animate", "Result", "Table", "Fit", "Sensitivity", "Uncertainty",
           "Error", "BadInput", "SimulationFailed", "ToleranceExceeded", "library_version"]

library_version = _lib.version().decode()


class Error(Exception):
    """A failure with the CLI's message and exit code."""

    exit_code = None

    def __init__(self, message, result=None):
        super().__init__(message)
        self.message = message
        self.result = result  # for a failed run: what it did (summary, rows so far)


class BadInput(Error, ValueError):
    """Exit code 2: an unknown key, an invalid value, an unreadable file."""

    exit_code = 2


class SimulationFailed(Error, RuntimeError):
    """Exit code 3: the solver failed, blew up, or the string wound fully."""

    exit_code = 3


class ToleranceExceeded(Error):
    """Exit code 1 (raised only on request, see compare)."""

    exit_code = 1


def _raise(status, result=None):
    message = status.message.decode()
    cls = {_lib.STATUS_BAD_INPUT: BadInput, _lib.STATUS_SIM_FAILED: SimulationFailed,
           _lib.STATUS_EXCEEDED: ToleranceExceeded}.get(status.code, Error)
    raise cls(message, result)


def _text(value):
    """A --set value as the CLI would be given it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return str(value)


def _assignments(set):
    if not set:
        return []
    items = set.items() if hasattr(set, "items") else set
    out = []
    for item in items:
        if isinstance(item, str):
            out.append(item)  # already "section.key=value"
        else:
            key, value = item
            out.append("%s=%s" % (key, _text(value)))
    return out


def _path(p):
    return None if p is None else os.fspath(p)


class _Config:
    def __init__(self, model, scenario, preset, set):
        sets, n = _lib.strings(_assignments(set))
        st = _lib.Status()
        path, pre = _path(scenario), preset
        self._ptr = _lib.config_build(model.encode(), path and path.encode(),
                                      pre and pre.encode(), sets, n, st)
        if not self._ptr:
            _raise(st)

    def __del__(self):
        if getattr(self, "_ptr", None):
            _lib.config_free(self._ptr)
            self._ptr = None

    @property
    def description(self):
        return _lib.config_description(self._ptr).decode()


class _Owned:
    """A C object, freed when the last Python object using it goes."""

    def __init__(self, ptr, free):
        self.ptr, self._free = ptr, free

    def __del__(self):
        if self.ptr:
            self._free(self.ptr)
            self.ptr = None


class Table:
    """Named columns of doubles, one row per output time (a trajectory, or
    the chain's node positions). t["name"] is a column as a numpy array."""

    name = None

    def __init__(self, ptr, owner):
        self._ptr = ptr
        self._owner = owner  # keeps the C object that owns ptr alive
        nrows, ncols = _lib.table_rows(ptr), _lib.table_columns(ptr)
        self.columns = [_lib.table_column_name(ptr, c).decode() for c in range(ncols)]
        if nrows:
            data = np.ctypeslib.as_array(_lib.table_data(ptr), shape=(nrows, ncols))
            self.data = data.copy()
        else:
            self.data = np.zeros((0, ncols))
        self.data.flags.writeable = False

    def __getitem__(self, name):
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise KeyError("no column %r (columns: %s)" % (name, ", ".join(self.columns))) from None

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return self.data.shape[0]

    def keys(self):
        return list(self.columns)

    def write_csv(self, path):
        """Writes the CSV through liblp's writer: the bytes `lp ... --out` writes."""
        st = _lib.Status()
        if _lib.table_save(self._ptr, os.fspath(path).encode(), st) != 0:
            _raise(st)


def _load(path, loader):
    st = _lib.Status()
    ptr = loader(os.fspath(path).encode(), st)
    if not ptr:
        _raise(st)
    t = Table(ptr, _Owned(ptr, _lib.table_free))
    t.name = os.fspath(path)
    return t


def load(path):
    """Reads a trajectory CSV with lp compare's checks."""
    return _load(path, _lib.table_load)


def load_nodes(path):
    """Reads the chain's node positions (`lp multibody --nodes`: t, x_0, y_0, ...)."""
    return _load(path, _lib.table_load_nodes)


class Result(Table):
    """One run: its trajectory (r["heavy_y"], r.columns, r.data), r.summary
    (the --json summary as a dict), r.summary_text (what lp prints) and, for
    a multibody run with nodes=True, r.nodes (t, x_0, y_0 .. x_N, y_N)."""

    def __init__(self, ptr, model):
        owner = _Owned(ptr, _lib.result_free)
        self.model = model
        self.name = model
        self.summary = json.loads(_lib.result_summary_json(ptr).decode())
        self.summary_text = _lib.result_summary_text(ptr).decode()
        super().__init__(_lib.result_trajectory(ptr), owner)
        nodes = _lib.result_nodes(ptr)
        self.nodes = Table(nodes, owner) if nodes else None

    def __repr__(self):
        s = self.summary
        return "<looping_pendulum.Result %s (%s): %s, %d rows>" % (
            s.get("model"), s.get("variant"), s.get("status"), len(self))


def run(model, preset=None, scenario=None, set=None, nodes=False):
    """Runs "reduced" or "multibody" as `lp MODEL [--scenario FILE] [--preset P]
    [--set k=v]...` would. set: a dict {"section.key": value} (or a list of
    "section.key=value" strings), applied in order. nodes=True keeps the
    chain's node positions (multibody). Returns a Result."""
    if model not in ("reduced", "multibody"):
        raise BadInput("model %r: expected reduced or multibody" % (model,))
    cfg = _Config(model, scenario, preset, set)
    flags = _lib.RUN_TRAJECTORY | (_lib.RUN_NODES if nodes else 0)
    st = _lib.Status()
    ptr = _lib.run(cfg._ptr, flags, st)
    if not ptr:
        _raise(st)
    result = Result(ptr, model)
    if st.code != 0:
        _raise(st, result)
    return result


def _as_table(x):
    if isinstance(x, Table):
        return x, getattr(x, "name", None)
    return load(x), os.fspath(x)


def _tolerances(tol):
    return ["%s=%s" % (k, _text(v)) for k, v in (tol or {}).items()]


def compare(a, b, tol=None, check=False):
    """The divergence of b from a as `lp compare A B --json` reports it, as a
    dict. a and b: Results, Tables, or trajectory CSV paths. tol: {"channel":
    value} (--tol); check=True raises ToleranceExceeded when one is exceeded
    (lp compare's exit 1), otherwise the report's "exceeded" flags say so."""
    ta, name_a = _as_table(a)
    tb, name_b = _as_table(b)
    tols, n = _lib.strings(_tolerances(tol))
    st = _lib.Status()
    ptr = _lib.compare_json(ta._ptr, tb._ptr, name_a and name_a.encode(),
                            name_b and name_b.encode(), tols, n, st)
    text = _lib.take_string(ptr)
    if text is None or (check and st.code != 0):
        _raise(st)
    return json.loads(text)


def _vary(key, spec):
    if isinstance(spec, str):
        return "%s=%s" % (key, spec)
    values = list(np.asarray(spec, dtype=float).ravel())
    return "%s=%s" % (key, ",".join(repr(float(v)) for v in values))


def _column(name, cells):
    """point and points as integers; numbers as floats (an empty cell NaN);
    anything else (status, message) as strings."""
    if name in ("point", "points"):
        return np.array([int(c) for c in cells], dtype=np.int64)
    try:
        return np.array([float(c) if c != "" else math.nan for c in cells], dtype=float)
    except ValueError:
        return np.array(cells, dtype=str)


def sweep(vary, model="reduced", preset=None, scenario=None, set=None, tol=None, threads=None):
    """A parameter grid as `lp sweep` runs it: vary is a dict {"section.key":
    "start:stop:count[:log]" or a list of values} (the last key varies
    fastest; bobs.mass_ratio and string.mass_ratio as in lp sweep). model:
    reduced, multibody or both. Returns a dict of numpy arrays, one per
    output column of lp sweep (numbers as floats, NaN where the CSV cell is
    empty; status and message columns as strings), in point order."""
    if model not in ("reduced", "multibody", "both"):
        raise BadInput("--model '%s': expected reduced, multibody or both" % (model,))
    cfg = _Config(model, scenario, preset, set)
    items = vary.items() if hasattr(vary, "items") else vary
    specs, nspecs = _lib.strings([_vary(k, v) for k, v in items])
    tols, ntols = _lib.strings(_tolerances(tol))
    st = _lib.Status()
    job = _lib.sweep_job_new(cfg._ptr, specs, nspecs, tols, ntols, st)
    if not job:
        _raise(st)
    try:
        if _lib.sweep_job_run(job, int(threads or 0), st) != 0:
            _raise(st)
        npoints, ncols = _lib.sweep_job_points(job), _lib.sweep_job_columns(job)
        out = {}
        for c in range(ncols):
            name = _lib.sweep_job_column_name(job, c).decode()
            cells = [_lib.sweep_job_cell(job, i, c).decode() for i in range(npoints)]
            out[name] = _column(name, cells)
        return out
    finally:
        _lib.sweep_job_free(job)


def data_path(*parts):
    """A file of the shipped data: data_path("examples", "fit_tracker.txt") is
    the worked example's Tracker export, data_path("reference",
    "paper_table.csv") the report's table (share/looping-pendulum beside the
    library, or $LP_DATA_DIR)."""
    buf = ctypes.create_string_buffer(4096)
    st = _lib.Status()
    if _lib.data_folder(buf, len(buf), st) != 0:
        _raise(st)
    return os.path.join(buf.value.decode(), *parts)


def keys():
    """Every scenario key: {"section.key": {"default", "type", "choices", "doc", ...}}
    with the defaults `lp keys` lists (the published script's)."""
    return {k["key"]: k for k in json.loads(_lib.take_string(_lib.keys_json()))}


from .experiment import Fit, Sensitivity, Uncertainty, animate, fit, sensitivity, uncertainty  # noqa: E402
