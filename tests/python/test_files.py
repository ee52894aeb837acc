"""Round trips through the files: what the package writes, the package and the command read back
unchanged; what the command writes, the package reads as the command's own data."""

import numpy as np
import pytest

import locoid


def assert_same_dataset(a, b):
    assert len(a) == len(b)
    for (ua, ya), (ub, yb) in zip(a.experiments, b.experiments):
        np.testing.assert_array_equal(ua, ub)
        np.testing.assert_array_equal(ya, yb)
    for xa, xb in zip(a.x0, b.x0):
        np.testing.assert_array_equal(xa, xb)
    for name in "ABCD":
        np.testing.assert_array_equal(getattr(a.truth, name), getattr(b.truth, name))


def test_dataset_round_trip(tmp_path, noise_free):
    path = tmp_path / "d.h5"
    locoid.write_dataset(path, noise_free)
    assert_same_dataset(noise_free, locoid.read_dataset(path))


def test_numpy_pairs_and_truth_round_trip(tmp_path):
    rng = np.random.default_rng(3)
    experiments = [(rng.standard_normal((50, 2)), rng.standard_normal((50, 1))),
                   (rng.standard_normal((70, 2)), rng.standard_normal((70, 1)))]
    truth = {"A": np.diag([0.5, -0.2]), "B": np.ones((2, 2)), "C": np.ones((1, 2)),
             "D": np.zeros((1, 2))}
    locoid.write_dataset(tmp_path / "d.h5", experiments, truth=truth, dt=0.01)
    back = locoid.read_dataset(tmp_path / "d.h5")
    assert back.dt == 0.01
    for (u, y), (ub, yb) in zip(experiments, back.experiments):
        np.testing.assert_array_equal(u, ub)
        np.testing.assert_array_equal(y, yb)
    np.testing.assert_array_equal(back.truth.A, truth["A"])


def test_output_only_dataset_round_trip(tmp_path):
    y = np.sin(0.3 * np.arange(200))[:, None]
    locoid.write_dataset(tmp_path / "d.h5", [(None, y)])
    (u, yb), = locoid.read_dataset(tmp_path / "d.h5").experiments
    assert u.shape == (200, 0)
    np.testing.assert_array_equal(y, yb)


def test_arrays_are_views_of_the_dataset(noise_free):
    u, y = noise_free.experiments[0]
    assert not u.flags.writeable and u.flags.c_contiguous and u.base is not None
    assert y.shape[1] == 3 and u.shape[1] == 2


def test_model_round_trip(tmp_path, noise_free):
    model = locoid.identify(noise_free, order=4, block_rows=8)
    model.save(tmp_path / "m.h5")
    back = locoid.load_model(tmp_path / "m.h5")
    for name in ["A", "B", "C", "D", "singular_values"]:
        np.testing.assert_array_equal(getattr(model, name), getattr(back, name))
    assert len(back.x0) == 3
    for a, b in zip(model.x0, back.x0):
        np.testing.assert_array_equal(a, b)
    assert (back.status, back.message) == (model.status, model.message)
    assert back.stage_seconds == model.stage_seconds and "total" in back.stage_seconds


def test_the_command_reads_what_the_package_writes(tmp_path, run_cli, noise_free):
    locoid.write_dataset(tmp_path / "d.h5", noise_free)
    locoid.identify(noise_free, order=4, block_rows=8).save(tmp_path / "m.h5")
    code, out, err = run_cli("score", tmp_path / "d.h5", tmp_path / "m.h5")
    assert code == 0, err
    assert '"markov_rel_error"' in out


def test_synth_lti_is_the_commands(tmp_path, run_cli):
    code, _, err = run_cli("synth", "lti", "--states", 3, "--inputs", 1, "--outputs", 2,
                           "--experiments", 2, "--samples", 100, "--snr", 30, "--seed", 5,
                           "-o", tmp_path / "cli.h5")
    assert code == 0, err
    mine = locoid.synth.lti(states=3, inputs=1, outputs=2, experiments=2, samples=100, snr=30,
                            seed=5)
    assert_same_dataset(mine, locoid.read_dataset(tmp_path / "cli.h5"))
    assert mine.truth.attributes["generator"] == "locoid synth lti"


def test_a_bad_file_is_a_file_error_with_the_commands_message(tmp_path, run_cli):
    bad = tmp_path / "not.h5"
    bad.write_text("not HDF5")
    with pytest.raises(locoid.FileError) as caught:
        locoid.read_dataset(bad)
    code, _, err = run_cli("score", bad, bad)
    assert code == 1
    assert err.strip() == "locoid: error: " + str(caught.value)
