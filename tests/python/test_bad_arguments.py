"""Bad arguments and bad files raise ValueError naming the argument or file:line: key."""
import numpy as np
import pytest

import spanbench as sb
from conftest import CONDITIONS, SENSOR


@pytest.fixture(scope="module")
def loaded(tiny):
    d = tiny["dir"]
    return (sb.load_world(str(d / "world")), sb.load_map(str(d / "map")),
            sb.load_flight(str(d / "flight")), d)


def test_arguments_are_named(loaded):
    world, prior, flight, d = loaded
    cases = [
        (lambda: sb.fly(world, frames=0), "frames: must be >= 1"),
        (lambda: sb.fly(world, sensor=SENSOR, out=str(d / "world")), "out: "),
        (lambda: sb.build_map(world=world, content="half"), "content: "),
        (lambda: sb.build_map(world=world, flight=flight), "world: give one of"),
        (lambda: sb.build_map(world=world, map_noise="loud"), "map_noise: "),
        (lambda: sb.make_localizer("nope", prior, flight.init), "method: no such method config"),
        (lambda: sb.localize(flight, [], prior), "methods: a non-empty list"),
        (lambda: sb.localize(flight, ["imu_csm", "imu_csm"], prior), "methods: distinct"),
        (lambda: sb.localize(flight, ["imu_csm"], prior, frames=-2), "frames: "),
        (lambda: sb.FrameResult(np.eye(4), status="fine"), "status: ok, degraded or lost"),
        (lambda: sb.FrameResult(np.eye(3)), "pose: expected a 4x4"),
        (lambda: sb.FrameResult(np.eye(4), covariance=np.ones((2, 2))), "covariance: "),
        (lambda: sb.score(world, flight, np.zeros((3, 7))), "estimate: expected an N x 8"),
        (lambda: sb.score(world, np.zeros((2, 8)), np.zeros((2, 8))), "groundtruth: row 0"),
        (lambda: sb.sample_world(-1), "index: must be >= 0"),
        (lambda: sb.set_threads(-1), "threads: "),
    ]
    loc = sb.make_localizer("imu_csm", prior, flight.init)
    cases += [
        (lambda: loc.process(flight.frame(0).points), "t_start: required"),
        (lambda: loc.process(flight.frame(0).points, np.zeros((2, 3)), 0.0), "imu: expected"),
        (lambda: loc.process(np.zeros((4, 2), np.float32), None, 0.0), "scan: expected"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError) as e:
            call()
        assert message in str(e.value), (message, str(e.value))


def test_bad_files_name_file_line_and_key(loaded, tmp_path):
    world, _, _, _ = loaded
    recipe = tmp_path / "recipe.yaml"
    recipe.write_text("name: x\ntowers: 3\nspan_m: 150\nspan_mm: 1\n")
    with pytest.raises(ValueError, match=f"{recipe}:4: span_mm: unknown key"):
        sb.generate_world(str(recipe))
    flight = tmp_path / "flight.yaml"
    flight.write_text("name: x\npattern: inspection\nspeed_kmh: 500\n")
    with pytest.raises(ValueError, match=f"{flight}:3: speed_kmh"):
        sb.fly(world, flight=str(flight), conditions=CONDITIONS)
    with pytest.raises(ValueError, match="nowhere: no such world directory"):
        sb.load_world(str(tmp_path / "nowhere"))
    exp = tmp_path / "exp.yaml"
    exp.write_text("name: e\nruns: [{name: a}]\nmethods: [imu_csm, python:no_such_module.X]\n")
    with pytest.raises(ValueError, match=f"{exp}:3: methods: cannot import no_such_module"):
        sb.run_experiment(exp, tmp_path / "out")
    exp.write_text("name: e\nruns: [{name: a}]\nmethods: [python:json.JSONDecoder]\n")
    with pytest.raises(ValueError, match="has no class JSONDecoder with a process"):
        sb.run_experiment(exp, tmp_path / "out")
    exp.write_text("name: e\nruns: [{name: a}]\nmethods: ['python:x..Y']\n")
    with pytest.raises(ValueError, match=f"{exp}:3: methods\\[0\\]: expected python:module.Class"):
        sb.run_experiment(exp, tmp_path / "out")
    exp.write_text("name: e\nruns: [{name: a}]\n"
                   "methods: [{name: m, method: 'python:a.B', set: {x: 1}}]\n")
    with pytest.raises(ValueError, match=f"{exp}:3: methods\\[0\\].set: "):
        sb.run_experiment(exp, tmp_path / "out")
    with pytest.raises(ValueError, match="shard: "):
        sb.run_experiment("configs/experiments/default.yaml", tmp_path / "out", shard=(3, 2))
    assert not (tmp_path / "out").exists()
