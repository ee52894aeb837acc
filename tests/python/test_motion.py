"""Motion from Python: BVH frames as numpy, learn -> walk -> eval on procedural walks, the same
numbers as the commands."""

import json
import os
import pathlib

import numpy as np
import pytest

import locoid


@pytest.fixture(scope="module")
def walks(tmp_path_factory, run_cli):
    directory = tmp_path_factory.mktemp("walks")
    code, _, err = run_cli("synth", "walk", "--trials", 5, "--fps", 30, "--seed", 3, "-o",
                           directory)
    assert code == 0, err
    return sorted(directory.glob("*.bvh"))


@pytest.fixture(scope="module")
def walk_model(walks):
    return locoid.learn(walks[:4])


def test_read_bvh(walks):
    bvh = locoid.read_bvh(walks[0])
    frames, skeleton = bvh["frames"], bvh["skeleton"]
    assert frames.ndim == 2 and frames.shape[1] == len(bvh["channels"])
    assert bvh["channels"][0].startswith(skeleton["names"][0] + ".")
    assert skeleton["parents"][0] == -1 and skeleton["offsets"].shape == (len(skeleton["names"]), 3)
    assert abs(bvh["frame_time_s"] - 1 / 30) < 1e-9


def test_walk_along_a_path_dict_and_json(walk_model, tmp_path):
    path = {"segments": [{"line": {"length": 3.0}}, {"arc": {"radius": 2.0, "angle_deg": 45}}]}
    out = walk_model.walk(path, speed=1.2, out=tmp_path / "w.bvh")
    again = walk_model.walk(json.dumps(path), speed=1.2)
    np.testing.assert_array_equal(out["frames"], again["frames"])
    assert out["frames"].shape[1] == len(out["channels"])
    np.testing.assert_allclose(locoid.read_bvh(tmp_path / "w.bvh")["frames"], out["frames"],
                               atol=1e-9)


def test_same_walk_as_the_command(walk_model, tmp_path, run_cli):
    walk_model.save(tmp_path / "walk.h5")
    (tmp_path / "path.json").write_text(json.dumps({"segments": [{"line": {"length": 4.0}}]}))
    code, _, err = run_cli("walk", tmp_path / "walk.h5", "--path", tmp_path / "path.json",
                           "-o", tmp_path / "cli.bvh")
    assert code == 0, err
    mine = locoid.load_walk_model(tmp_path / "walk.h5").walk(tmp_path / "path.json")
    np.testing.assert_array_equal(locoid.read_bvh(tmp_path / "cli.bvh")["frames"], mine["frames"])


def test_eval_is_the_commands(walk_model, walks, tmp_path, run_cli):
    walk_model.save(tmp_path / "walk.h5")
    mine = locoid.eval(walk_model, [walks[4]])
    code, out, err = run_cli("eval", tmp_path / "walk.h5", walks[4])
    assert code == 0, err
    assert mine == json.loads(out)
    assert mine["model"]["joint_angle_deg"]["mean"] < mine["baseline_mean_pose"][
        "joint_angle_deg"]["mean"]


def test_motion_errors(walk_model, tmp_path):
    with pytest.raises(locoid.FileError, match="segments"):
        walk_model.walk({"segments": [{"line": {"lenght": 1}}]})
    with pytest.raises(locoid.DataError, match="exactly one of"):
        walk_model.walk(None)
    with pytest.raises(TypeError, match="unexpected keyword 'sped'"):
        walk_model.walk({"segments": []}, sped=1)
    with pytest.raises(locoid.FileError):
        locoid.read_bvh(tmp_path / "missing.bvh")


def test_pelvis_window_is_the_commands(walk_model, walks, tmp_path, run_cli):
    walk_model.save(tmp_path / "walk.h5")
    code, _, err = run_cli("walk", tmp_path / "walk.h5", "--pelvis-from", walks[4],
                           "--pelvis-window", 0.5, 3.0, "-o", tmp_path / "cli.bvh")
    assert code == 0, err
    mine = walk_model.walk(None, pelvis_from=str(walks[4]), pelvis_window=[0.5, 3.0])
    np.testing.assert_array_equal(locoid.read_bvh(tmp_path / "cli.bvh")["frames"], mine["frames"])
    with pytest.raises(locoid.DataError, match="two times in seconds"):
        walk_model.walk(None, pelvis_from=str(walks[4]), pelvis_window=[0.5])


def test_learn_warns_when_the_models_own_walk_is_not_its_captures():
    # The second Bandai actor's one tired capture: its model's straight walk swings the knees
    # 0.63x as far as the capture (metrics/own_walk.hpp); `locoid learn` prints the same line.
    data = os.environ.get("LOCOID_DATA") or os.environ.get("LOCOID_DATA_DIR", "")
    capture = pathlib.Path(data) / "mocap" / "bandai_namco_dataset1" / "dataset-1_walk_tired_001.bvh"
    if not data or not capture.is_file():
        pytest.skip(f"no {capture} (scripts/fetch_data.sh, docs/data.md)")
    with pytest.warns(UserWarning, match="knee range per stride"):
        locoid.learn([capture])
