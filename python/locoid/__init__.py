"""locoid from Python: multi-dataset PO-MOESP identification, the model and dataset files, the
scores, the validation suite with Python functions as implementations, and the locomotion model.
docs/python.md is the guide; __init__.pyi has the types."""

from locoid.errors import DataError, Error, FileError, InternalError, TimeLimitExceeded
from locoid._locoid import Dataset, Model, identify
from locoid import synth, suite
from locoid._files import load_model, read_dataset, score, write_dataset
from locoid.motion import WalkModel, eval, learn, load_walk_model, read_bvh

__all__ = [
    "Dataset", "DataError", "Error", "FileError", "InternalError", "Model", "TimeLimitExceeded",
    "WalkModel", "eval", "identify", "learn", "load_model", "load_walk_model", "read_bvh",
    "read_dataset", "score", "suite", "synth", "write_dataset",
]
