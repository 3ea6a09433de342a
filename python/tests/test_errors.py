"""Errors become exceptions: ValidationError carries each problem's path, rule and value (and the
file's line where io has one); misuse of the API is a UsageError, never a crash."""
import json

import pytest

import mote
from conftest import ROOT

BAD_RADIUS = {
    "format": "mote.scene",
    "version": 4,
    "emitters": [{"name": "bad", "emitter": {"physics": {"collider": {"type": "sphere", "radius": -1}}}}],
}


def write(tmp_path, document, name="bad.scene.json"):
    path = tmp_path / name
    path.write_text(json.dumps(document, indent=2))
    return path


def test_a_negative_radius_is_a_validation_error_with_path_rule_and_value(tmp_path):
    path = write(tmp_path, BAD_RADIUS)
    with pytest.raises(mote.ValidationError) as caught:
        mote.open_scene(path)
    e = caught.value
    assert isinstance(e, ValueError)
    [problem] = e.problems
    assert problem.path == "emitters[0].emitter.physics.collider.radius.value"
    assert problem.rule == "must be > 0"
    assert problem.value == "-1"
    assert problem.file == str(path)
    assert problem.line > 0 and problem.column > 0
    # The message reads like the CLI's: file:line:column: path: rule, got value.
    assert str(e) == f"{path}:{problem.line}:{problem.column}: {problem.path}: must be > 0, got -1"


def test_every_problem_of_a_file_is_reported(tmp_path):
    document = json.loads(json.dumps(BAD_RADIUS))
    document["world"] = {"fixed_dt": -2.0}
    problems = pytest.raises(mote.ValidationError, mote.open_scene, write(tmp_path, document)).value.problems
    assert {p.path for p in problems} >= {"world.fixed_dt", "emitters[0].emitter.physics.collider.radius.value"}


def test_a_bad_emitter_file_is_a_validation_error(tmp_path):
    path = tmp_path / "bad.emitter.json"
    path.write_text(json.dumps({"format": "mote.emitter", "version": 4, "spawning": {"rate": -5}}))
    with pytest.raises(mote.ValidationError) as caught:
        mote.load_emitter(path)
    assert any(p.path == "spawning.rate" and p.value == "-5" for p in caught.value.problems)


def test_settings_broken_from_python_are_reported_when_the_world_is_built():
    scene = mote.open_scene(ROOT / "scenes" / "fountain.scene.json")
    scene.collision_iterations = 0
    with pytest.raises(mote.ValidationError) as caught:
        mote.World(scene)
    assert [(p.path, p.value) for p in caught.value.problems] == [("world.collision_iterations", "0")]
    with pytest.raises(mote.UsageError, match="one of"):
        scene.update_mode = "sometimes"


def test_a_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        mote.open_scene(tmp_path / "none.scene.json")


def test_misuse_is_a_usage_error(sand_world):
    with pytest.raises(mote.UsageError, match="no instance is named 'nope'"):
        sand_world.stats("nope")
    with pytest.raises(mote.UsageError, match="not alive"):
        sand_world.particles(mote.EmitterId(7, 3))
    with pytest.raises(mote.UsageError, match="dt must be"):
        sand_world.step(float("nan"))
    with pytest.raises(mote.UsageError, match="frames must be"):
        sand_world.run(-1)
    with pytest.raises(mote.UsageError, match="EmitterId or a name"):
        sand_world.play(3.5)
    with pytest.raises(mote.UsageError, match="scene's instances"):
        sand_world.destroy_emitter("sand")


def test_a_destroyed_emitter_is_a_usage_error(sand_world):
    emitter = mote.load_emitter(ROOT / "presets" / "burst.emitter.json")
    id = sand_world.create_emitter(emitter, name="burst")
    sand_world.destroy_emitter(id)
    for call in (sand_world.stats, sand_world.events, sand_world.particles, sand_world.play, sand_world.state):
        with pytest.raises(mote.UsageError, match="not alive"):
            call(id)
