"""Motion capture and the locomotion model: what `locoid bvh`, `learn`, `walk` and `eval` do,
with numpy frames and dicts in place of the files (docs/locomotion.md is the method)."""

import os

from locoid import _locoid

WalkModel = _locoid.WalkModel


def _paths(paths):
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    return [os.fspath(p) for p in paths]


def read_bvh(path):
    """A BVH file as {"skeleton": {"names", "parents", "offsets" (J, 3), "channels",
    "end_sites"}, "channels": ["Hips.Xposition", ...], "frames": (F, channels) array in the
    file's units and degrees, "frame_time_s"}."""
    return _locoid.read_bvh(os.fspath(path))


def learn(paths, **options):
    """The locomotion model from BVH captures on one skeleton, as `locoid learn`. Options as its
    flags: orders (7 ints: preprocessing, ps, s1..s5, or one for all), block_rows (likewise, 0 =
    identify's default), fps (the models' rate, every capture resampled to it; default 30,
    0 keeps the captures' own), state_memory (seconds)."""
    return _locoid.learn(_paths(paths), **options)


def load_walk_model(path):
    """A locomotion model file written by `locoid learn` or WalkModel.save."""
    return _locoid.load_walk_model(os.fspath(path))


def eval(model, capture_paths, **options):  # noqa: A001 - the command's name
    """`locoid eval`: the joint-angle error, footskate and gait metrics of `model` (a WalkModel or
    its file) on held-out captures, against the mean-pose and nearest-trial baselines: a dict per
    capture, a list for several. Options: contact_height (m), skate_speed (m/s), average_frames."""
    if isinstance(model, (str, os.PathLike)):
        model = load_walk_model(model)
    return _locoid.evaluate(model, _paths(capture_paths), **options)
