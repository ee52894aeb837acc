# Types of the locoid package (docs/python.md). Arrays are numpy float64; time series are
# (N, channels), one row per sample, as in the files.
from os import PathLike
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from locoid import suite as suite, synth as synth
from locoid.errors import (DataError as DataError, Error as Error, FileError as FileError,
                           InternalError as InternalError, TimeLimitExceeded as TimeLimitExceeded)

ArrayLike = npt.ArrayLike
Path = Union[str, PathLike]
Experiment = Tuple[Optional[ArrayLike], ArrayLike]  # (u (N, m) or None, y (N, p))

class Model:
    def __init__(self, *, A: ArrayLike, B: ArrayLike, C: ArrayLike, D: ArrayLike,
                 x0: Optional[Sequence[ArrayLike]] = ..., singular_values: Optional[ArrayLike] = ...,
                 status: Optional[str] = ..., message: Optional[str] = ...) -> None: ...
    @property
    def A(self) -> np.ndarray: ...  # read-only views of the model's own memory
    @property
    def B(self) -> np.ndarray: ...
    @property
    def C(self) -> np.ndarray: ...
    @property
    def D(self) -> np.ndarray: ...
    @property
    def x0(self) -> list[np.ndarray]: ...  # one per experiment, or empty
    @property
    def singular_values(self) -> np.ndarray: ...
    @property
    def order(self) -> int: ...
    @property
    def status(self) -> str: ...  # "success", "ill_conditioned", ... (the model file's status)
    @property
    def message(self) -> str: ...
    @property
    def stage_seconds(self) -> dict[str, float]: ...  # hankel, rfactor, svd, ac, bd, x0, ...
    @property
    def seconds(self) -> float: ...
    @property
    def implementation(self) -> str: ...
    @property
    def attributes(self) -> dict[str, Union[int, float, str]]: ...  # the /model attributes
    def simulate(self, u: ArrayLike, x0: Optional[ArrayLike] = ...) -> np.ndarray: ...
    def save(self, path: Path) -> None: ...

ModelLike = Union[Model, Mapping[str, Any], Any]  # anything with A, B, C, D

class Dataset:
    def __init__(self, experiments: Sequence[Experiment], truth: Optional[ModelLike] = ...,
                 x0: Optional[Sequence[Optional[ArrayLike]]] = ...,
                 dt: Optional[float] = ...) -> None: ...
    @property
    def experiments(self) -> list[Tuple[np.ndarray, np.ndarray]]: ...  # read-only views
    @property
    def x0(self) -> list[Optional[np.ndarray]]: ...
    @property
    def dt(self) -> Optional[float]: ...
    @property
    def truth(self) -> Optional[Model]: ...  # attributes: the generator's settings
    def __len__(self) -> int: ...

Experiments = Union[Dataset, Sequence[Experiment]]

def identify(experiments: Experiments, *, order: Union[int, str, None] = ...,
             block_rows: Union[int, str, None] = ..., order_rule: str = ..., bd: str = ...,
             x0: str = ..., rfactor: str = ..., stability: str = ...,
             stability_margin: float = ..., threads: int = ..., no_feedthrough: bool = ...,
             remove_mean: bool = ...) -> Model: ...
def load_model(path: Path) -> Model: ...
def read_dataset(path: Path) -> Dataset: ...
def write_dataset(path: Path, experiments: Experiments, truth: Optional[ModelLike] = ...,
                  x0: Optional[Sequence[Optional[ArrayLike]]] = ...,
                  dt: Optional[float] = ...) -> None: ...
def score(model: Union[ModelLike, Path], dataset: Union[Experiments, Path]) -> dict[str, Any]: ...

Motion = dict[str, Any]  # {"skeleton", "channels", "frames" (F, channels), "frame_time_s"}

class WalkModel:
    def walk(self, path: Union[Mapping[str, Any], str, PathLike, None] = ..., *,
             speed: Optional[float] = ..., fps: Optional[float] = ...,
             start_pose: Optional[str] = ..., pelvis_from: Optional[str] = ...,
             foot_lock: bool = ..., out: Optional[Path] = ...) -> Motion: ...
    def save(self, path: Path) -> None: ...
    @property
    def frame_time_s(self) -> float: ...
    @property
    def mean_speed_m_s(self) -> float: ...
    @property
    def skeleton(self) -> dict[str, Any]: ...

def read_bvh(path: Path) -> Motion: ...
def learn(paths: Union[Path, Iterable[Path]], *, orders: Union[int, Sequence[int], str, None] = ...,
          block_rows: Union[int, Sequence[int], str, None] = ..., fps: Optional[float] = ...,
          state_memory: Optional[float] = ...) -> WalkModel: ...
def load_walk_model(path: Path) -> WalkModel: ...
def eval(model: Union[WalkModel, Path], capture_paths: Union[Path, Iterable[Path]], *,
         contact_height: float = ..., skate_speed: float = ...,
         average_frames: int = ...) -> Union[dict[str, Any], list[dict[str, Any]]]: ...
