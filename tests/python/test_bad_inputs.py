"""Property-style: random shapes, dtypes, NaN and empty lists (fixed seed) into every entry point.
The only outcomes are a result or locoid.Error / ValueError (TypeError for a keyword of the
wrong type), never a crash or another exception."""

import numpy as np
import pytest

import locoid

ALLOWED = (locoid.Error, ValueError)


def random_array(rng):
    kind = rng.integers(0, 10)
    shape = tuple(int(s) for s in rng.integers(0, 40, size=rng.integers(0, 4)))
    if kind == 0:
        return None
    if kind == 1:
        return np.zeros(shape, dtype=complex)
    if kind == 2:
        return np.array(["x"] * int(np.prod(shape))).reshape(shape)
    if kind == 3:
        return [[1, 2], [3]]  # ragged
    if kind == 4:
        return np.ones(shape, dtype=bool)
    a = rng.standard_normal(shape)
    if kind == 5 and a.size:
        a.flat[rng.integers(0, a.size)] = np.nan
    if kind == 6 and a.size:
        a.flat[rng.integers(0, a.size)] = np.inf
    if kind == 7:
        return a.astype(np.float32)
    if kind == 8:
        return (a * 10).astype(np.int64) if a.size else a
    return a


def random_experiments(rng):
    pick = rng.integers(0, 6)
    if pick == 0:
        return []
    if pick == 1:
        return "experiments"
    if pick == 2:
        return [random_array(rng)]
    n, m, p = (int(v) for v in rng.integers(0, 4, size=3))
    out = []
    for _ in range(rng.integers(1, 4)):
        N = int(rng.integers(0, 60))
        u = rng.standard_normal((N, m)) if rng.random() < 0.8 else random_array(rng)
        y = rng.standard_normal((N + int(rng.integers(-1, 2)) * (rng.random() < 0.2), p)) \
            if rng.random() < 0.8 else random_array(rng)
        out.append((u, y))
    return out


@pytest.mark.parametrize("seed", range(8))
def test_identify_never_crashes(seed):
    rng = np.random.default_rng(seed)
    for _ in range(60):
        experiments = random_experiments(rng)
        order = [None, 0, 1, 2, 5, -1, "auto", "x"][rng.integers(0, 8)]
        block_rows = [None, 1, 3, 10, 100][rng.integers(0, 5)]
        try:
            model = locoid.identify(experiments, order=order, block_rows=block_rows)
        except ALLOWED as e:
            assert str(e)
        else:
            assert isinstance(model, locoid.Model)
            assert np.all(np.isfinite(model.A))


@pytest.mark.parametrize("seed", range(4))
def test_models_scores_and_files_never_crash(seed, tmp_path):
    rng = np.random.default_rng(100 + seed)
    for k in range(60):
        fields = {name: random_array(rng) if rng.random() < 0.5 else
                  rng.standard_normal(tuple(int(s) for s in rng.integers(0, 4, size=2)))
                  for name in "ABCD"}
        try:
            model = locoid.Model(**fields)
        except ALLOWED:
            model = None
        experiments = random_experiments(rng)
        try:
            locoid.write_dataset(tmp_path / f"d{k}.h5", experiments,
                                 truth=fields if rng.random() < 0.3 else None)
            locoid.read_dataset(tmp_path / f"d{k}.h5")
        except ALLOWED:
            pass
        if model is not None:
            try:
                locoid.score(model, experiments)
            except ALLOWED:
                pass
            try:
                model.simulate(random_array(rng), random_array(rng))
            except ALLOWED:
                pass


def test_named_errors():
    with pytest.raises(ValueError, match=r"experiments\[0\] y: expected a 2-D array \(N, "
                                         r"channels\), got an array of shape \(10,\)"):
        locoid.identify([(None, np.ones(10))])
    with pytest.raises(ValueError, match="got dtype complex128"):
        locoid.identify([(None, np.ones((10, 1), dtype=complex))])
    with pytest.raises(ValueError, match=r"got \[\]"):
        locoid.identify([])
    with pytest.raises(locoid.DataError, match="NaN"):
        y = np.random.default_rng(1).standard_normal((100, 1))
        y[5] = np.nan
        locoid.identify([(None, y)])
    with pytest.raises(TypeError, match="dt: expected a number of seconds, got str"):
        locoid.Dataset([(None, np.ones((10, 1)))], dt="0.1")
    with pytest.raises(locoid.FileError, match="no-such.h5"):
        locoid.load_model("no-such.h5")
