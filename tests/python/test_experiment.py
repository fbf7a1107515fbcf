"""A Python Localizer subclass inside an experiment, beside a built-in method."""
import importlib
import json
import sys

import numpy as np
import pytest

import spanbench as sb
from conftest import CONDITIONS, FRAMES, MAP_FRAMES, SENSOR, TINY_RECIPE, run_cli

METHODS_PY = '''
import numpy as np
import spanbench


class ConstantVelocity(spanbench.Localizer):
    """The known start moved on at the start velocity: T0 + v0 (t - t0)."""

    def process(self, scan, imu, t_start):
        pose = self.init.T_map_lidar0.copy()
        pose[:3, 3] += self.init.v_map0 * (t_start - self.init.t0)
        sigma = 0.5 + (t_start - self.init.t0)
        return pose, np.diag([sigma ** 2] * 3)


class HeldStart(spanbench.Localizer):
    """The start pose, said to be degraded from the second frame on."""

    def process(self, scan, imu, t_start):
        assert scan.dtype.names == ("x", "y", "z", "intensity", "ring", "time")
        assert imu.shape[1] == 7
        status = "ok" if t_start == self.init.t0 else "degraded"
        return spanbench.FrameResult(self.init.T_map_lidar0, status=status)


class Broken(spanbench.Localizer):
    def process(self, scan, imu, t_start):
        raise RuntimeError("broken on purpose")
'''


def experiment(d, methods):
    return (f"name: python_methods\nworld: {d / 'tiny.yaml'}\nconditions: {CONDITIONS}\n"
            f"sensor: {SENSOR}\nmapping_frames: {MAP_FRAMES}\nframes: {FRAMES}\n"
            "snapshot_frame: -1\nruns:\n  - {name: pass, speed_kmh: 30}\nmethods:\n"
            + "".join(f"  - {m}\n" for m in methods))


@pytest.fixture()
def setup(tmp_path):
    (tmp_path / "tiny.yaml").write_text(TINY_RECIPE)
    (tmp_path / "tiny_methods.py").write_text(METHODS_PY)
    return tmp_path


def test_python_methods_run_beside_built_in_ones(setup):
    d = setup
    exp = d / "python.yaml"
    exp.write_text(experiment(d, ["imu_csm", "python:tiny_methods.ConstantVelocity",
                                  "{name: held, method: python:tiny_methods.HeldStart}"]))
    report = sb.run_experiment(exp, d / "out")
    methods = report["runs"][0]["methods"]
    assert list(methods) == ["imu_csm", "ConstantVelocity", "held"]
    for m in methods.values():
        assert m["frames"] == FRAMES
    # Its estimate is what the class returned, scored and bounded as any method's.
    run = d / "out" / report["runs"][0]["name"]
    estimate = sb.load_tum(run / "estimate_ConstantVelocity.tum")
    truth = sb.load_tum(run / "groundtruth.tum")
    v0 = (truth[1, 1:4] - truth[0, 1:4]) / (truth[1, 0] - truth[0, 0])
    expected = truth[0, 1:4] + np.outer(estimate[:, 0] - truth[0, 0], v0)
    np.testing.assert_allclose(estimate[:, 1:4], expected, rtol=0, atol=1e-6)
    assert methods["ConstantVelocity"]["nees"] is not None
    assert methods["held"]["nees"] is None  # no covariance stated
    assert "| ConstantVelocity |" in (d / "out/report.md").read_text()
    # The built-in method beside them scores exactly as `spanbench run` scores it alone.
    alone = d / "alone.yaml"
    alone.write_text(experiment(d, ["imu_csm"]))
    run_cli("run", alone, "--out", d / "cli")
    cli = sb.run_experiment(alone, d / "py")  # and the module runs it as the CLI does
    for r in (cli, json.loads((d / "cli/report.json").read_text())):
        a, b = dict(methods["imu_csm"]), dict(r["runs"][0]["methods"]["imu_csm"])
        a.pop("frame_ms"), b.pop("frame_ms")
        assert a == b


def test_the_cli_runs_python_methods_through_the_module(setup):
    d = setup
    exp = d / "python.yaml"
    exp.write_text(experiment(d, ["imu_csm", "python:tiny_methods.ConstantVelocity"]))
    run_cli("run", exp, "--out", d / "cli")
    sb.run_experiment(exp, d / "py")
    cli = json.loads((d / "cli/report.json").read_text())
    assert list(cli["runs"][0]["methods"]) == ["imu_csm", "ConstantVelocity"]
    name = cli["runs"][0]["name"]
    for f in ("estimate_ConstantVelocity.tum", "estimate_imu_csm.tum"):
        assert (d / "cli" / name / f).read_bytes() == (d / "py" / name / f).read_bytes()
    bad = d / "bad.yaml"
    bad.write_text(experiment(d, ["python:tiny_methods.Missing"]))
    code, _, err = run_cli("run", bad, "--out", d / "bad_out", expect=2)
    assert f"{bad}:11: methods: tiny_methods has no class Missing" in err
    assert not (d / "bad_out").exists()


def test_an_exception_in_process_reaches_the_caller(setup):
    d = setup
    exp = d / "broken.yaml"
    exp.write_text(experiment(d, ["python:tiny_methods.Broken"]))
    with pytest.raises(RuntimeError, match="broken on purpose"):
        sb.run_experiment(exp, d / "out")
    assert not (d / "out").exists()


def test_a_python_class_in_localize(tiny, setup):
    sys.path.insert(0, str(setup))
    try:
        methods = importlib.import_module("tiny_methods")
    finally:
        sys.path.remove(str(setup))
    flight = sb.load_flight(str(tiny["dir"] / "flight"))
    prior = sb.load_map(str(tiny["dir"] / "map"))
    runs = sb.localize(flight, ["imu_csm", methods.HeldStart], prior, frames=3)
    assert [r.name for r in runs] == ["imu_csm", "HeldStart"]
    assert runs[1].status == ["ok", "degraded", "degraded"]
    np.testing.assert_allclose(runs[1].estimate[:, 1:4],
                               np.repeat(flight.groundtruth[:1, 1:4], 3, axis=0), atol=1e-9)
