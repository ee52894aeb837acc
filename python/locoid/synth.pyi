from typing import Optional

from locoid import Dataset

def lti(*, states: int = ..., inputs: int = ..., outputs: int = ..., experiments: int = ...,
        samples: int = ..., samples_max: Optional[int] = ..., pole_radius: float = ...,
        min_pole_radius: float = ..., snr: float = ..., no_feedthrough: bool = ...,
        seed: int = ..., input: str = ...) -> Dataset: ...
