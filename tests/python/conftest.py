"""Shared set-up of the Python module's tests: a tiny corridor flown by the CLI.

Run by ctest (tests/python/CMakeLists.txt) with Debian's python3 and pytest, PYTHONPATH at the
built module and SPANBENCH_CLI at the built command line; from the source root, so that
configs/ and worlds/ resolve.
"""
import json
import os
import subprocess

import pytest

TINY_RECIPE = ("name: tiny\ntowers: 3\nspan_m: 150\nspan_variation_m: 0\n"
               "terrain: {cell_m: 8, margin_m: 40}\ntrees: {count: 0}\n")
SENSOR = "configs/sensors/vlp16_single.yaml"  # one ray per beam: fast and exact
CONDITIONS = "configs/conditions/ideal.yaml"
MAP_FRAMES = 100
FRAMES = 6
METHODS = ["imu_csm", "secant_plus"]


def cli_path():
    path = os.environ.get("SPANBENCH_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("SPANBENCH_CLI must name the built spanbench executable")
    return path


def run_cli(*args, expect=0):
    """Runs `spanbench ARGS`; returns (exit code, stdout, stderr), failing on another code."""
    p = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if expect is not None and p.returncode != expect:
        pytest.fail(f"spanbench {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
    return p.returncode, p.stdout, p.stderr


@pytest.fixture(scope="session")
def tiny(tmp_path_factory):
    """The CLI's world, map, six-frame flight, estimates and scores of the tiny corridor."""
    d = tmp_path_factory.mktemp("tiny")
    (d / "tiny.yaml").write_text(TINY_RECIPE)
    run_cli("world", "--config", d / "tiny.yaml", "--out", d / "world")
    run_cli("map", "--world", d / "world", "--out", d / "map", "--sensor", SENSOR,
            "--conditions", CONDITIONS, "--frames", MAP_FRAMES)
    run_cli("fly", "--world", d / "world", "--flight", "configs/flights/inspect.yaml",
            "--sensor", SENSOR, "--conditions", CONDITIONS, "--frames", FRAMES,
            "--out", d / "flight")
    scores = {}
    for m in METHODS:
        run_cli("localize", "--map", d / "map", "--flight", d / "flight", "--method", m,
                "--out", d / "est")
        _, out, _ = run_cli("score", "--json", "--world", d / "world", "--flight",
                            d / "flight", "--estimate", d / "est" / f"estimate_{m}.tum")
        scores[m] = json.loads(out)[f"estimate_{m}"]
    return {"dir": d, "scores": scores}
