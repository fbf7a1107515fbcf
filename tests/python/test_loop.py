"""World -> fly -> map -> localize -> score through the module, against the CLI's files."""
import numpy as np

import spanbench as sb
from conftest import CONDITIONS, FRAMES, MAP_FRAMES, METHODS, SENSOR, run_cli


def test_world_and_map_are_the_clis(tiny, tmp_path):
    d = tiny["dir"]
    world = sb.generate_world(str(d / "tiny.yaml"))
    assert world.name == "tiny" and world.towers.shape == (3, 3)
    world.save(str(tmp_path / "world"))
    assert (tmp_path / "world/world.yaml").read_bytes() == (d / "world/world.yaml").read_bytes()
    assert (tmp_path / "world/world.ply").read_bytes() == (d / "world/world.ply").read_bytes()
    built = sb.build_map(world=sb.load_world(str(d / "world")), sensor=SENSOR,
                         conditions=CONDITIONS, frames=MAP_FRAMES)
    assert built.wire_count > 0
    built.save(str(tmp_path / "map"))
    assert (tmp_path / "map/map.yaml").read_bytes() == (d / "map/map.yaml").read_bytes()
    assert (tmp_path / "map/towers.pcd").read_bytes() == (d / "map/towers.pcd").read_bytes()


def test_sampled_world_is_the_clis(tmp_path):
    run_cli("world", "--sample", 1, "--seed", 3, "--out", tmp_path / "cli")
    world = sb.sample_world(0, seed=3)
    assert world.name == "sample-3-000" and world.description.startswith("sample-3-000: ")
    world.save(str(tmp_path / "py"))
    cli = tmp_path / "cli/sample-3-000"
    for f in ("world.yaml", "world.ply", "recipe.yaml"):
        assert (tmp_path / "py" / f).read_bytes() == (cli / f).read_bytes(), f
    # recipe.yaml loads back into the same world.
    again = sb.generate_world(str(tmp_path / "py/recipe.yaml"))
    assert again.recipe_yaml == world.recipe_yaml


def test_live_flight_is_the_recorded_one(tiny, tmp_path):
    d = tiny["dir"]
    world = sb.load_world(str(d / "world"))
    # Recorded by the module as `spanbench fly` records it.
    sb.fly(world, sensor=SENSOR, conditions=CONDITIONS, frames=FRAMES, out=str(tmp_path / "f"))
    for f in ("groundtruth.tum", "trajectory.tum", "imu.csv", "scans/000005.pcd"):
        assert (tmp_path / "f" / f).read_bytes() == (d / "flight" / f).read_bytes(), f
    live = sb.fly(world, sensor=SENSOR, conditions=CONDITIONS, frames=FRAMES)
    recorded = sb.load_flight(str(d / "flight"))
    assert len(live) == len(recorded) == FRAMES
    np.testing.assert_array_equal(live.groundtruth, recorded.groundtruth)
    np.testing.assert_array_equal(live.imu, recorded.imu)
    for frame in live:
        other = recorded.frame(frame.index)
        assert frame.t_start == other.t_start
        assert frame.points.dtype.names == ("x", "y", "z", "intensity", "ring", "time", "label")
        assert len(frame.points) > 100
        np.testing.assert_array_equal(frame.points, other.points)
        np.testing.assert_array_equal(frame.imu, other.imu)
        assert frame.imu.shape[1] == 7 and len(frame.imu) > 0


def test_localize_and_score_match_the_cli(tiny):
    d = tiny["dir"]
    world = sb.load_world(str(d / "world"))
    prior = sb.load_map(str(d / "map"))
    live = sb.fly(world, sensor=SENSOR, conditions=CONDITIONS, frames=FRAMES)
    runs = sb.localize(live, METHODS, prior)
    assert [r.name for r in runs] == METHODS
    for run in runs:
        cli = sb.load_tum(str(d / "est" / f"estimate_{run.name}.tum"))
        # The estimate's rows are the numbers its TUM file holds, bit for bit.
        np.testing.assert_array_equal(run.estimate, cli)
        # The statuses timing.csv logged.
        rows = [r.split(",") for r in (d / "est/timing.csv").read_text().splitlines()[1:]]
        assert run.status == [r[4] for r in rows if r[0] == run.name]
        # Scored as `spanbench score --json` scores the file: the same JSON, number for number.
        assert sb.score(world, live, run) == tiny["scores"][run.name]
        assert sb.score(world, live, run.estimate) == tiny["scores"][run.name]
        assert sb.score(world, live.groundtruth, str(d / "est" / f"estimate_{run.name}.tum")) \
            == tiny["scores"][run.name]
    assert tiny["scores"]["secant_plus"]["frames"] == FRAMES


def test_frame_by_frame_is_the_runs_estimate(tiny):
    d = tiny["dir"]
    prior = sb.load_map(str(d / "map"))
    flight = sb.load_flight(str(d / "flight"))
    by_frame = sb.make_localizer("secant_plus", prior, flight.init)
    by_array = sb.make_localizer("secant_plus", prior, flight.init)
    assert by_frame.name == "secant_plus"
    cli = sb.load_tum(str(d / "est/estimate_secant_plus.tum"))
    for k, frame in enumerate(flight):
        result = by_frame.process(frame)
        pose, covariance, status = by_array.process(frame.points, frame.imu, frame.t_start)
        np.testing.assert_array_equal(result.pose, pose)
        assert status == result.status == "ok"
        assert covariance.shape == (6, 6) and np.all(np.diag(covariance) > 0)
        assert result.wall_ms > 0
        # The TUM file rounds to 1e-9 m.
        np.testing.assert_allclose(pose[:3, 3], cli[k, 1:4], rtol=0, atol=1e-9)
        assert frame.t_start == cli[k, 0]
