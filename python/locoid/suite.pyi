from os import PathLike
from typing import Any, Callable, Mapping, Optional, Sequence, Union

Implementation = Union[str, Callable[[list, Optional[int], int], Any]]

def run(implementations: Optional[Mapping[str, Implementation]] = ..., cases: str = ...,
        quick: bool = ..., out: Union[str, PathLike, None] = ...,
        judge: Union[str, Sequence[str], None] = ..., baseline: Union[str, PathLike, None] = ...,
        impl_timeout: float = ..., data: Union[str, PathLike, None] = ..., no_data: bool = ...,
        keep_failed: Union[str, PathLike, None] = ...) -> dict[str, Any]: ...
