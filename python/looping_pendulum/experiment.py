# SPDX-License-Identifier: GPL-3.0-or-later
"""The experiment from Python: fits to measured data, sensitivities, Monte
Carlo uncertainty and the animation, each the CLI's command through liblp.

    fit = lp.fit("tracker.txt", {"rod.mu": (0.1, 0.5), "data.t0": (0, 0.2)})
    fit.values["rod.mu"], fit.stderr["rod.mu"]    # as `lp fit --json` reports them
    fit.plot("fit.png")
    u = lp.uncertainty({"rod.mu": 0.01}, samples=500)
    u.report["drop_std"], u.samples["drop"]

The reports are the dicts the CLI's --json files hold (the same bytes, but
for the wall times), the texts what it prints. Every call releases the GIL."""
import ctypes
import json
import math
import os

import numpy as np

from . import _lib


def _fmt(x):
    return repr(float(x)) if isinstance(x, (float, np.floating)) else str(x)


class _Scenario:
    """lp_scenario_args, with its strings kept alive."""

    def __init__(self, model, preset, scenario, set):
        from . import _assignments, _path
        path = _path(scenario)
        self._keep = [s and s.encode() for s in (model, path, preset)]
        self._sets = _lib.strings(_assignments(set))
        self.args = _lib.ScenarioArgs(self._keep[0], self._keep[1], self._keep[2],
                                      self._sets[0], self._sets[1])


def _check(ptr, st):
    if not ptr:
        from . import _raise
        _raise(st)
    return ptr


def _table_from_columns(columns):
    """A dict of equal-length columns (one of them "t") as an lp_table."""
    from . import BadInput, Table
    if isinstance(columns, Table):
        return None, columns._ptr, getattr(columns, "name", None)
    names = list(columns.keys())
    if "t" not in names:
        raise BadInput("data columns: need a time column 't' (got %s)" % ", ".join(names))
    names.remove("t")
    names.insert(0, "t")
    cols = [np.asarray(columns[n], dtype=float).ravel() for n in names]
    if len({len(c) for c in cols}) != 1:
        raise BadInput("data columns: every column needs as many values as 't'")
    data = np.ascontiguousarray(np.column_stack(cols), dtype=float)
    cnames = _lib.strings(names)
    st = _lib.Status()
    ptr = _check(_lib.table_new(cnames[0], len(names),
                                data.ctypes.data_as(ctypes.POINTER(ctypes.c_double)),
                                data.shape[0], st), st)
    return ptr, ptr, None


class _Data:
    """fit's data: paths, dicts of columns or Tables, one or a list."""

    def __init__(self, data):
        items = data if isinstance(data, (list, tuple)) else [data]
        files, tables, names, self._owned = [], [], [], []
        for item in items:
            if isinstance(item, (str, os.PathLike)):
                files.append(os.fspath(item))
                continue
            owned, ptr, name = _table_from_columns(item)
            if owned:
                self._owned.append(owned)
            tables.append(ptr)
            names.append(name or "columns %d" % (len(tables)))
        self.files = _lib.strings(files)
        self.tables = _lib.pointers(tables)
        self.names = _lib.strings(names)

    def __del__(self):
        for ptr in getattr(self, "_owned", []):
            _lib.table_free(ptr)


def _strings_of(mapping, fmt):
    return _lib.strings([fmt(k, v) for k, v in (mapping or {}).items()])


class _Job:
    """A liblp job handle: its report and text, a call that writes files
    (fit.png, the --out-dir files) and the free when the object goes."""

    _free = None

    def __init__(self, job, report, text):
        self._job = job
        self.report = json.loads(report(job).decode())
        self.text = text(job).decode()

    def _write(self, call, path):
        st = _lib.Status()
        if call(self._job, os.fspath(path).encode(), st) != 0:
            from . import _raise
            _raise(st)

    def __del__(self):
        if getattr(self, "_job", None):
            type(self)._free(self._job)
            self._job = None


class Fit(_Job):
    """A fit as `lp fit --json` reports it: values and stderr (dicts by key,
    SI units), covariance and correlation (numpy, in the order of keys),
    chi2, dof, p, converged, residuals (every datum: t or, for a drop
    table's row, mass_ratio; channel, value, sigma, model, residual in
    sigmas, file, line), report (the dict), text (what lp fit prints) and
    plot(path) (fit.png)."""

    _free = staticmethod(lambda job: _lib.fit_job_free(job))

    def __init__(self, job):
        super().__init__(job, _lib.fit_job_report, _lib.fit_job_text)
        r = self.report
        self.keys = [p["key"] for p in r["parameters"]]
        self.values = {p["key"]: p["value"] for p in r["parameters"]}
        self.stderr = {p["key"]: (math.inf if p["stderr"] is None else p["stderr"])
                       for p in r["parameters"]}
        self.correlation = np.array(r["correlation"], dtype=float)
        s = np.array([self.stderr[k] for k in self.keys])
        self.covariance = self.correlation * np.outer(s, s)
        self.chi2, self.dof = r["chi2"], r["dof"]
        self.p = math.nan if r["p_value"] is None else r["p_value"]
        self.converged = r["converged"]
        rows = r["residuals"]
        self.residuals = {
            "t": np.array([x.get("t", math.nan) for x in rows], dtype=float),
            "mass_ratio": np.array([x.get("mass_ratio", math.nan) for x in rows], dtype=float),
            "channel": np.array([x["quantity"] for x in rows], dtype=str),
            "value": np.array([x["measured"] for x in rows], dtype=float),
            "sigma": np.array([x["sigma"] for x in rows], dtype=float),
            "model": np.array([x["model"] for x in rows], dtype=float),
            "residual": np.array([x["residual"] for x in rows], dtype=float),
            "file": np.array([x["file"] for x in rows], dtype=str),
            "line": np.array([x["line"] for x in rows], dtype=np.int64),
        }

    def plot(self, path):
        """Writes the CLI's fit.png: the data against the fitted model, and the residuals."""
        self._write(_lib.fit_job_plot, path)

    def __repr__(self):
        vals = ", ".join("%s = %.6g +- %.2g" % (k, self.values[k], self.stderr[k])
                         for k in self.keys)
        return "<looping_pendulum.Fit %s; chi2/dof %.3g>" % (vals, self.chi2 / max(self.dof, 1))


def fit(data, free, model="reduced", preset=None, scenario=None, set=None, track=None,
        reading=None, sigma=None, starts=None, threads=None, jacobian=None):
    """Fits scenario keys to measured data as `lp fit` does. data: a path (a
    trajectory CSV, a Tracker export, a drop table), a dict of columns with
    a time column "t" (NaN: not measured), a Table, or a list of them. free:
    {"section.key": (lo, hi)} (data.t0: the release time in the data's
    clock). track: {"track name": "heavy" | "light"}. reading: "drop" or
    "depth" (drop tables). The rest as lp fit's options. Returns a Fit."""
    sc = _Scenario(model, preset, scenario, set)
    d = _Data(data)
    frees = _strings_of(free, lambda k, v: "%s=%s:%s" % (k, _fmt(v[0]), _fmt(v[1])))
    tracks = _strings_of(track, lambda k, v: "%s=%s" % (k, v))
    enc = [x and x.encode() for x in (reading, jacobian)]
    req = _lib.FitRequest(sc.args, d.files[0], d.files[1],
                          ctypes.cast(d.tables[0], _lib._tables), d.names[0], d.tables[1],
                          frees[0], frees[1], tracks[0], tracks[1], enc[0], float(sigma or 0),
                          int(starts or 0), int(threads or 0), enc[1], 0.0)
    st = _lib.Status()
    return Fit(_check(_lib.fit_job_run(ctypes.byref(req), st), st))


class Sensitivity:
    """`lp sensitivity --json`'s report (report), and by key: derivative
    (d drop / d key, SI), elasticity, d_arrest_time; drop and arrest_time;
    text (what lp sensitivity prints)."""

    def __init__(self, job):
        try:
            self.report = json.loads(_lib.sensitivity_job_report(job).decode())
            self.text = _lib.sensitivity_job_text(job).decode()
        finally:
            _lib.sensitivity_job_free(job)
        rows = self.report["sensitivities"]
        self.derivative = {x["key"]: x["derivative"] for x in rows}
        self.elasticity = {x["key"]: x["elasticity"] for x in rows}
        self.d_arrest_time = {x["key"]: x["d_arrest_time"] for x in rows}
        self.drop, self.arrest_time = self.report["drop"], self.report["arrest_time"]


def sensitivity(model="reduced", keys=None, check=False, step=None, threads=None, preset=None,
                scenario=None, set=None):
    """d(drop at arrest)/d(key) as `lp sensitivity` gives it, for keys (a
    list of "section.key"; None: every physical key). Returns a Sensitivity."""
    sc = _Scenario(model, preset, scenario, set)
    ks = _lib.strings(list(keys or []))
    req = _lib.SensitivityRequest(sc.args, ks[0], ks[1], int(bool(check)), float(step or 0),
                                  int(threads or 0))
    st = _lib.Status()
    return Sensitivity(_check(_lib.sensitivity_job_run(ctypes.byref(req), st), st))


def _table_dict(ptr):
    from . import Table
    t = Table(ptr, None)
    return {name: t[name] for name in t.columns}


class Uncertainty(_Job):
    """`lp uncertainty --json`'s report (report), the samples (a dict of
    numpy arrays: sample, each uncertain key's drawn value, drop,
    arrest_time, status: 0 arrested, 1 not arrested, 2 rejected, 3 failed),
    drops (the drops of the samples that ran), band (t, p05, median, p95 of
    heavy_y(t)), text, and write(dir) (the CLI's --out-dir files)."""

    _free = staticmethod(lambda job: _lib.uncertainty_job_free(job))

    def __init__(self, job):
        super().__init__(job, _lib.uncertainty_job_report, _lib.uncertainty_job_text)
        self.samples = _table_dict(_lib.uncertainty_job_samples(job))
        self.band = _table_dict(_lib.uncertainty_job_band(job))
        status = self.samples["status"]
        self.drops = self.samples["drop"][status <= 1]

    def write(self, directory):
        """uncertainty.json, uncertainty.png and samples.csv into directory."""
        self._write(_lib.uncertainty_job_write, directory)


def _uncertain_spec(key, value):
    if isinstance(value, (tuple, list)):
        return "%s=%s:%s" % (key, _fmt(value[0]), value[1])
    return "%s=%s" % (key, _fmt(value))


def uncertainty(uncertain, samples=None, seed=1, model="reduced", preset=None, scenario=None,
                set=None, data=None, track=None, threads=None):
    """Monte Carlo as `lp uncertainty` runs it. uncertain: {"section.key":
    sigma} or {"section.key": (sigma, "normal" | "uniform")}. data: paths of
    measured heavy-bob data for the band's figure. Same seed, same numbers,
    whatever the thread count. Returns an Uncertainty."""
    sc = _Scenario(model, preset, scenario, set)
    specs = _strings_of(uncertain, _uncertain_spec)
    files = _lib.strings([os.fspath(p) for p in ([data] if isinstance(data, (str, os.PathLike))
                                                  else (data or []))])
    tracks = _strings_of(track, lambda k, v: "%s=%s" % (k, v))
    req = _lib.UncertaintyRequest()
    _lib.uncertainty_request_init(ctypes.byref(req))
    req.scenario = sc.args
    req.uncertain, req.nuncertain = specs
    req.samples = int(samples or 0)
    req.seed = int(seed)
    req.data_files, req.ndata_files = files
    req.tracks, req.ntracks = tracks
    req.threads = int(threads or 0)
    st = _lib.Status()
    return Uncertainty(_check(_lib.uncertainty_job_run(ctypes.byref(req), st), st))


def animate(runs, out, fps=None, slow=None, size=None, t_start=None, t_end=None, still=None,
            still_time=None, labels=None, nodes=None, model="reduced", preset=None,
            scenario=None, set=None):
    """Writes the GIF `lp animate` writes of one or two runs (Results, Tables
    or trajectory CSV paths) and returns its frame count. A multibody Result
    run with nodes=True brings its chain's nodes; nodes= gives them for the
    others (paths or Tables, one per run, None where there are none). The
    scenario options give the rod and string the runs ran with (the report's
    experiment by default); size: (width, height) in pixels."""
    from . import Table, load
    items = list(runs) if isinstance(runs, (list, tuple)) else [runs]
    tables = [r if isinstance(r, Table) else load(r) for r in items]
    node_tables = list(nodes) if nodes is not None else [getattr(t, "nodes", None) for t in tables]
    node_tables += [None] * (len(tables) - len(node_tables))
    keep = []
    for k, n in enumerate(node_tables):
        if isinstance(n, (str, os.PathLike)):
            node_tables[k] = _load_nodes(n)
        keep.append(node_tables[k])
    sc = _Scenario(model, preset, scenario, set)
    trajs = _lib.pointers([t._ptr for t in tables])
    nps = _lib.pointers([n._ptr if n is not None else None for n in node_tables])
    labs = (ctypes.c_char_p * max(len(tables), 1))(
        *[(labels[k].encode() if labels and k < len(labels) and labels[k] else None)
          for k in range(len(tables))])
    req = _lib.AnimateRequest()
    _lib.animate_request_init(ctypes.byref(req))
    req.scenario = sc.args
    req.trajectories = ctypes.cast(trajs[0], _lib._tables)
    req.nodes = ctypes.cast(nps[0], _lib._tables)
    req.labels = ctypes.cast(labs, _lib._strs)
    req.ntrajectories = len(tables)
    for name, value in (("fps", fps), ("slow", slow), ("t_start", t_start), ("t_end", t_end),
                        ("still_time", still_time)):
        if value is not None:
            setattr(req, name, float(value))
    if size is not None:
        req.width, req.height = int(size[0]), int(size[1])
    still_b = still and os.fspath(still).encode()
    req.still = still_b
    st = _lib.Status()
    frames = _lib.animate(ctypes.byref(req), os.fspath(out).encode(), st)
    if frames == 0:
        from . import _raise
        _raise(st)
    return frames


def _load_nodes(path):
    """The chain's node positions (lp multibody --nodes) as a Table."""
    from . import load_nodes
    return load_nodes(path)
