"""write_dataset and score: the conveniences around the extension's Dataset (a list of (u, y)
pairs or a Dataset; a model or dataset given by its file name)."""

import os

from locoid import _locoid


def write_dataset(path, experiments, truth=None, x0=None, dt=None):
    """Writes a dataset file (atomically): `experiments` a locoid.Dataset or a list of (u, y)
    pairs; `truth` a Model (or anything with A, B, C, D), stored as /truth."""
    if isinstance(experiments, _locoid.Dataset) and truth is None and x0 is None and dt is None:
        dataset = experiments
    else:
        if isinstance(experiments, _locoid.Dataset):
            experiments = experiments.experiments
        dataset = _locoid.Dataset(experiments, truth=truth, x0=x0, dt=dt)
    _locoid.write_dataset(os.fspath(path), dataset)


def score(model, dataset):
    """The scores of `locoid score` as a dict: `model` a Model, a model file's path or anything
    with A, B, C, D; `dataset` a Dataset, a dataset file's path or a list of (u, y) pairs."""
    model_name, dataset_name = "model", "dataset"
    if isinstance(model, (str, os.PathLike)):
        model_name = os.fspath(model)
        model = _locoid.load_model(model_name)
    if isinstance(dataset, (str, os.PathLike)):
        dataset_name = os.fspath(dataset)
        dataset = _locoid.read_dataset(dataset_name)
    return _locoid.score(model, dataset, model_name, dataset_name)


def read_dataset(path):
    """The dataset file at `path` as a locoid.Dataset (FileError naming what is wrong)."""
    return _locoid.read_dataset(os.fspath(path))


def load_model(path):
    """The model file at `path` as a locoid.Model (FileError naming what is wrong)."""
    return _locoid.load_model(os.fspath(path))
