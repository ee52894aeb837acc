"""locoid.identify: exact on noise-free multi-experiment data, the same model as `locoid
identify` on the same file, the command's options and messages."""

import numpy as np
import pytest

import locoid


def test_noise_free_multi_experiment_markov_error(noise_free):
    model = locoid.identify(noise_free.experiments, order=4, block_rows=8)
    scores = locoid.score(model, noise_free)
    assert scores["markov_rel_error"] < 1e-10
    assert model.status == "success" and model.order == 4
    assert len(model.x0) == 3


def test_automatic_order_and_block_rows(noise_free):
    model = locoid.identify(noise_free)
    assert model.order == 4
    assert model.attributes["block_rows"] > 4


def test_same_model_as_the_command(tmp_path, run_cli, noise_free):
    locoid.write_dataset(tmp_path / "d.h5", noise_free)
    code, _, err = run_cli("identify", tmp_path / "d.h5", "--order", 4, "--block-rows", 8,
                           "--rfactor", "stream", "--bd", "eq11", "-o", tmp_path / "m.h5")
    assert code == 0, err
    cli = locoid.load_model(tmp_path / "m.h5")
    mine = locoid.identify(locoid.read_dataset(tmp_path / "d.h5"), order=4, block_rows=8,
                           rfactor="stream", bd="eq11")
    for name in ["A", "B", "C", "D", "singular_values"]:
        np.testing.assert_array_equal(getattr(mine, name), getattr(cli, name), err_msg=name)
    for a, b in zip(mine.x0, cli.x0):
        np.testing.assert_array_equal(a, b)
    assert mine.attributes["bd_method"] == cli.attributes["bd_method"] == "eq11"


def test_simulate_reproduces_noise_free_outputs(noise_free):
    model = locoid.identify(noise_free, order=4, block_rows=8)
    (u, y) = noise_free.experiments[1]
    np.testing.assert_allclose(model.simulate(u, model.x0[1]), y, atol=1e-8 * np.abs(y).max())
    assert model.simulate(u).shape == y.shape


def test_a_bad_option_has_the_commands_message(tmp_path, run_cli, noise_free):
    with pytest.raises(locoid.DataError) as caught:
        locoid.identify(noise_free, rfactor="fast")
    locoid.write_dataset(tmp_path / "d.h5", noise_free)
    code, _, err = run_cli("identify", tmp_path / "d.h5", "--rfactor", "fast", "-o",
                           tmp_path / "m.h5")
    assert code == 1
    assert err.strip() == "locoid: error: " + str(caught.value)
    assert "expected one of qr, stream, gram, auto, got 'fast'" in str(caught.value)


def test_unknown_keyword_and_wrong_type():
    with pytest.raises(TypeError, match="unexpected keyword 'rfactr'.*rfactor"):
        locoid.identify([(None, np.ones((10, 1)))], rfactr="qr")
    with pytest.raises(TypeError, match="threads: expected int, got str"):
        locoid.identify([(None, np.ones((10, 1)))], threads="2")


def test_output_only(noise_free):
    t = np.arange(400)
    y = np.stack([np.sin(0.2 * t), np.cos(0.5 * t + 1)], axis=1)
    model = locoid.identify([(None, y)], order=4)
    assert model.B.shape == (4, 0) and model.D.shape == (2, 0)
    fit = locoid.score(model, [(None, y)])
    assert fit["fit_percent_min"] > 99


def test_options_reach_the_identification(noise_free):
    model = locoid.identify(noise_free, order=4, block_rows=8, no_feedthrough=True,
                            remove_mean=True, stability="none", x0="eq16", threads=2)
    assert np.all(model.D == 0)
    assert model.attributes["x0_method"] == "eq16"
