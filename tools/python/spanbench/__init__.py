"""spanbench: the closed loop of LiDAR localization along power lines, from Python.

Worlds, flights, prior maps, every built-in localizer frame by frame, scores and whole
experiments, through the same C++ calls as the `spanbench` command line (docs/python.md).
Bad arguments and bad input files raise ValueError naming the argument or file:line: key.
"""
import importlib
import json
import os
import sys

import numpy as np

from ._spanbench import (  # noqa: F401  (the module's interface)
    BuiltinLocalizer,
    Flight,
    Frame,
    FrameResult,
    Init,
    MethodRun,
    PriorMap,
    World,
    __version__,
    build_map,
    fly,
    generate_world,
    load_flight,
    load_map,
    load_world,
    localize,
    make_localizer,
    sample_world,
    set_threads,
)
from . import _spanbench

PYTHON_PREFIX = "python:"


class Localizer:
    """Base class of a localizer written in Python.

    The closed loop makes one instance per run, `cls(prior_map, init)`, and calls
    `process(scan, imu, t_start)` once per frame: `scan` a structured array (x y z intensity
    ring time; sensor frame, time after t_start), `imu` the N x 7 samples since the last call
    (t gx gy gz ax ay az), `t_start` the scan's start time [s]. Return a FrameResult, a 4x4
    T_map_lidar at t_start, or (pose, covariance or None[, status]).
    """

    def __init__(self, prior_map, init):
        self.prior_map = prior_map
        self.init = init

    def process(self, scan, imu, t_start):
        raise NotImplementedError(type(self).__name__ + ".process")


def score(world, groundtruth, estimate, cruise_speed_mps=0.0):
    """Scores an estimate as `spanbench score` does; the same JSON object, as a dict.

    groundtruth: a Flight or N x 8 TUM rows; estimate: a MethodRun, N x 8 TUM rows or the
    path of a TUM file.
    """
    if isinstance(estimate, (str, os.PathLike)):
        estimate = load_tum(estimate)
    if isinstance(groundtruth, (str, os.PathLike)):
        groundtruth = load_tum(groundtruth)
    return json.loads(_spanbench._score_json(world, groundtruth, estimate, cruise_speed_mps))


def load_tum(path):
    """A TUM file ("t tx ty tz qx qy qz qw" per line) as N x 8 rows."""
    rows = np.loadtxt(path, comments="#", ndmin=2)
    if rows.shape[1] != 8:
        raise ValueError(f"{path}: expected 8 columns (t tx ty tz qx qy qz qw)")
    return rows


def _resolve(entry, experiment):
    """The class a `python:module.Class` entry names, imported as Python imports it (the
    experiment file's folder is tried after sys.path)."""
    where = f"{entry['file']}:{entry['line']}: methods"
    path = entry["target"][len(PYTHON_PREFIX):]
    module_name, _, class_name = path.rpartition(".")
    if not module_name:
        raise ValueError(f"{where}: {entry['target']}: expected python:module.Class")
    folder = os.path.dirname(os.path.abspath(experiment))
    added = folder not in sys.path
    if added:
        sys.path.append(folder)
    try:
        module = importlib.import_module(module_name)
    except ImportError as e:
        raise ValueError(f"{where}: cannot import {module_name} ({e})") from e
    finally:
        if added:
            sys.path.remove(folder)
    cls = getattr(module, class_name, None)
    if not isinstance(cls, type) or not callable(getattr(cls, "process", None)):
        raise ValueError(f"{where}: {module_name} has no class {class_name} with a process()")
    return cls


def run_experiment(experiment, out, record=False, shard=None, force=False,
                   max_points=100000):
    """Runs an experiment file as `spanbench run EXPERIMENT --out OUT` does, with its
    `python:module.Class` methods beside the built-in ones; returns report.json as a dict.

    shard: (K, N) runs grid points K, K+N, ... into a partial report (spanbench merge).
    """
    experiment = os.fspath(experiment)
    out = os.fspath(out)
    classes = {}
    for entry in _spanbench._external_methods(experiment, max_points):
        classes[entry["target"]] = _resolve(entry, experiment)
    _spanbench._run_experiment(experiment, out, classes, record=record,
                               shard=tuple(shard) if shard is not None else None,
                               force=force, max_points=max_points)
    with open(os.path.join(out, "report.json"), encoding="utf-8") as f:
        return json.load(f)
