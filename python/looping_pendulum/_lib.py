# SPDX-License-Identifier: GPL-3.0-or-later
"""ctypes declarations of liblp's C API (include/lp/lp.h).

ctypes releases the GIL for the length of every call into the library, so
runs on different threads proceed side by side.
"""
import ctypes
import ctypes.util
import os

from . import _config

STATUS_OK, STATUS_EXCEEDED, STATUS_BAD_INPUT, STATUS_SIM_FAILED = 0, 1, 2, 3
RUN_TRAJECTORY, RUN_NODES = 1, 2


class Status(ctypes.Structure):
    _fields_ = [("code", ctypes.c_int), ("message", ctypes.c_char * 1024)]


def _candidates():
    env = os.environ.get("LOOPING_PENDULUM_LIBRARY")
    if env:
        yield env
    here = os.path.dirname(os.path.abspath(__file__))
    yield os.path.normpath(os.path.join(here, _config.LIBRARY))
    found = ctypes.util.find_library("lp")
    if found:
        yield found
    yield "liblp.so.%d" % _config.SOVERSION


def _load():
    errors = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            errors.append("%s: %s" % (path, e))
    raise ImportError("looping_pendulum: cannot load liblp (set LOOPING_PENDULUM_LIBRARY):\n  "
                      + "\n  ".join(errors))


lib = _load()

_p = ctypes.c_void_p
_s = ctypes.c_char_p
_z = ctypes.c_size_t
_st = ctypes.POINTER(Status)
_strs = ctypes.POINTER(ctypes.c_char_p)


def _fn(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


version = _fn("lp_version", _s)
data_folder = _fn("lp_data_folder", ctypes.c_int, ctypes.c_char_p, _z, _st)
free = _fn("lp_free", None, _p)
config_build = _fn("lp_config_build", _p, _s, _s, _s, _strs, _z, _st)
config_free = _fn("lp_config_free", None, _p)
config_description = _fn("lp_config_description", _s, _p)
config_get = _fn("lp_config_get", ctypes.c_int, _p, _s, ctypes.c_char_p, _z, _st)
keys_json = _fn("lp_keys_json", _p)
table_rows = _fn("lp_table_rows", _z, _p)
table_columns = _fn("lp_table_columns", _z, _p)
table_column_name = _fn("lp_table_column_name", _s, _p, _z)
table_data = _fn("lp_table_data", ctypes.POINTER(ctypes.c_double), _p)
table_load = _fn("lp_table_load", _p, _s, _st)
table_load_nodes = _fn("lp_table_load_nodes", _p, _s, _st)
table_save = _fn("lp_table_save", ctypes.c_int, _p, _s, _st)
table_free = _fn("lp_table_free", None, _p)
run = _fn("lp_run", _p, _p, ctypes.c_uint, _st)
result_trajectory = _fn("lp_result_trajectory", _p, _p)
result_nodes = _fn("lp_result_nodes", _p, _p)
result_summary_json = _fn("lp_result_summary_json", _s, _p)
result_summary_text = _fn("lp_result_summary_text", _s, _p)
result_free = _fn("lp_result_free", None, _p)
compare_json = _fn("lp_compare_json", _p, _p, _p, _s, _s, _strs, _z, _st)
sweep_job_new = _fn("lp_sweep_job_new", _p, _p, _strs, _z, _strs, _z, _st)
sweep_job_points = _fn("lp_sweep_job_points", _z, _p)
sweep_job_columns = _fn("lp_sweep_job_columns", _z, _p)
sweep_job_column_name = _fn("lp_sweep_job_column_name", _s, _p, _z)
sweep_job_run = _fn("lp_sweep_job_run", ctypes.c_int, _p, ctypes.c_int, _st)
sweep_job_cell = _fn("lp_sweep_job_cell", _s, _p, _z, _z)
sweep_job_free = _fn("lp_sweep_job_free", None, _p)


_d = ctypes.c_double
_i = ctypes.c_int
_tables = ctypes.POINTER(ctypes.c_void_p)


class ScenarioArgs(ctypes.Structure):
    _fields_ = [("model", _s), ("scenario_file", _s), ("preset", _s), ("sets", _strs),
                ("nsets", _z)]


class FitRequest(ctypes.Structure):
    _fields_ = [("scenario", ScenarioArgs), ("data_files", _strs), ("ndata_files", _z),
                ("data_tables", _tables), ("data_table_names", _strs), ("ndata_tables", _z),
                ("free", _strs), ("nfree", _z), ("tracks", _strs), ("ntracks", _z),
                ("reading", _s), ("sigma", _d), ("starts", _i), ("threads", _i),
                ("jacobian", _s), ("fd_step", _d)]


class SensitivityRequest(ctypes.Structure):
    _fields_ = [("scenario", ScenarioArgs), ("keys", _strs), ("nkeys", _z), ("check", _i),
                ("step", _d), ("threads", _i)]


class UncertaintyRequest(ctypes.Structure):
    _fields_ = [("scenario", ScenarioArgs), ("uncertain", _strs), ("nuncertain", _z),
                ("samples", _z), ("seed", ctypes.c_ulong), ("data_files", _strs),
                ("ndata_files", _z), ("tracks", _strs), ("ntracks", _z), ("threads", _i)]


class AnimateRequest(ctypes.Structure):
    _fields_ = [("scenario", ScenarioArgs), ("trajectories", _tables), ("nodes", _tables),
                ("labels", _strs), ("ntrajectories", _z), ("fps", _d), ("slow", _d),
                ("t_start", _d), ("t_end", _d), ("width", _i), ("height", _i),
                ("still", _s), ("still_time", _d)]


table_new = _fn("lp_table_new", _p, _strs, _z, ctypes.POINTER(_d), _z, _st)
fit_job_run = _fn("lp_fit_job_run", _p, ctypes.POINTER(FitRequest), _st)
fit_job_report = _fn("lp_fit_job_report", _s, _p)
fit_job_text = _fn("lp_fit_job_text", _s, _p)
fit_job_plot = _fn("lp_fit_job_plot", _i, _p, _s, _st)
fit_job_free = _fn("lp_fit_job_free", None, _p)
sensitivity_job_run = _fn("lp_sensitivity_job_run", _p, ctypes.POINTER(SensitivityRequest), _st)
sensitivity_job_report = _fn("lp_sensitivity_job_report", _s, _p)
sensitivity_job_text = _fn("lp_sensitivity_job_text", _s, _p)
sensitivity_job_free = _fn("lp_sensitivity_job_free", None, _p)
uncertainty_request_init = _fn("lp_uncertainty_request_init", None,
                               ctypes.POINTER(UncertaintyRequest))
uncertainty_job_run = _fn("lp_uncertainty_job_run", _p, ctypes.POINTER(UncertaintyRequest), _st)
uncertainty_job_report = _fn("lp_uncertainty_job_report", _s, _p)
uncertainty_job_text = _fn("lp_uncertainty_job_text", _s, _p)
uncertainty_job_samples = _fn("lp_uncertainty_job_samples", _p, _p)
uncertainty_job_band = _fn("lp_uncertainty_job_band", _p, _p)
uncertainty_job_write = _fn("lp_uncertainty_job_write", _i, _p, _s, _st)
uncertainty_job_free = _fn("lp_uncertainty_job_free", None, _p)
animate_request_init = _fn("lp_animate_request_init", None, ctypes.POINTER(AnimateRequest))
animate = _fn("lp_animate", _z, ctypes.POINTER(AnimateRequest), _s, _st)


def strings(items):
    """A C array of char * (kept alive by the returned object)."""
    enc = [s.encode() for s in items]
    return (ctypes.c_char_p * max(len(enc), 1))(*enc), len(enc)


def pointers(items):
    """A C array of void * (kept alive by the returned object)."""
    return (ctypes.c_void_p * max(len(items), 1))(*items), len(items)


def take_string(ptr):
    """A library-owned char * as str, freed."""
    if not ptr:
        return None
    try:
        return ctypes.string_at(ptr).decode()
    finally:
        free(ptr)
