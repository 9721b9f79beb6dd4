"""Type stubs of polyview._polyview (python/src): what editors complete and type checkers check."""
import os
from typing import Any, Literal, Mapping, Sequence, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

# A scene file path, JSON text (a str starting with "{"), or the scene as a dict.
Scene = Union[str, os.PathLike[str], Mapping[str, Any]]
# {JSON pointer: value}, as -D /pointer=value.
Overrides = Mapping[str, Any]
Aov = Literal["Z", "weights", "dominant"]
FloatImage = npt.NDArray[np.float32]

class RendererInfo(TypedDict):
    backend: str
    device: str
    gl_renderer: str
    gl_version: str
    renderers_made: int
    meshes_loaded: int
    setup_s: float
    load_s: float

class Renderer:
    def __init__(self, backend: Literal["auto", "egl", "osmesa"] = "auto") -> None: ...
    @overload
    def render(self, scene: Scene, frame: int = 0, overrides: Overrides | None = None, aovs: None = None) -> FloatImage: ...
    @overload
    def render(self, scene: Scene, frame: int = 0, overrides: Overrides | None = None, *,
               aovs: Sequence[Aov]) -> dict[str, FloatImage]: ...
    def project(self, scene: Scene, frame: int = 0, overrides: Overrides | None = None) -> npt.NDArray[np.float64]: ...
    @property
    def info(self) -> RendererInfo: ...
    def close(self) -> None: ...
    def __enter__(self) -> "Renderer": ...
    def __exit__(self, *args: object) -> None: ...

@overload
def read_image(path: str | os.PathLike[str], aovs: Literal[False] = False) -> FloatImage: ...
@overload
def read_image(path: str | os.PathLike[str], aovs: Literal[True]) -> dict[str, FloatImage]: ...
def write_image(path: str | os.PathLike[str], array: npt.ArrayLike, metadata: Mapping[str, str] | None = None,
                bit_depth: int = 0) -> None: ...
def compare(a: str | os.PathLike[str], b: str | os.PathLike[str], *, fail: float = 1e-6, failpercent: float = 0.0,
            hardfail: float | None = None, warn: float = 1e-6, warnpercent: float = 0.0, perceptual: bool = False,
            flip: bool = False, flip_fail: float | None = None, flip_warn: float | None = None,
            flip_ppd: float = ..., ssim: bool = False, ssim_fail: float | None = None,
            ssim_warn: float | None = None, diff: str | os.PathLike[str] | None = None, scale: float = 1.0,
            diff_map: Literal["absolute", "flip"] = "absolute") -> dict[str, Any]: ...
def validate(scene: Scene, overrides: Overrides | None = None, load_meshes: bool = True) -> dict[str, Any]: ...
def contact_sheet(frames: Sequence[npt.ArrayLike], labels: Sequence[str] | None = None, columns: int = 0,
                  thumb_width: int = 240) -> FloatImage: ...
