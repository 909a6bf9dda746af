"""Type stubs of the native module (crates/flycrane-py); the package re-exports them."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

__all__ = ["Plan", "Scene", "SceneError", "__version__", "_bench", "parameters", "plan", "planners"]
__version__: str

_PathLike = Union[str, "os.PathLike[str]"]

class SceneError(ValueError):
    """A scene that cannot be loaded: str(e) is flycrane's message (file:line:column: key:
    what is wrong); the attributes locate it (None where unknown)."""

    file: str
    line: Optional[int]
    column: Optional[int]
    key: Optional[str]

@final
class Scene:
    """A FlyCrane scene (9 numbers per configuration: x, y, z in m; phi, theta, sigma, a16,
    a23, a45 in degrees) or a 2-D cost map (x, y)."""

    @staticmethod
    def from_file(path: _PathLike) -> "Scene":
        """The scene file at ``path`` (TOML, docs/scenes.md); raises SceneError."""
    @staticmethod
    def from_toml(text: str, base_dir: Optional[_PathLike] = None) -> "Scene":
        """A scene from TOML text; files it names are read relative to ``base_dir``."""
    @staticmethod
    def builtin(name: str) -> "Scene":
        """A built-in scene (``Scene.builtins()`` lists them)."""
    @staticmethod
    def builtins() -> List[str]:
        """The names of the built-in scenes."""
    @staticmethod
    def costmap(
        grid: npt.ArrayLike,
        extent: Sequence[float],
        start: Sequence[float],
        goal: Sequence[float],
        *,
        name: str = "costmap",
        discs: Optional[Sequence[Sequence[float]]] = None,
        polygons: Optional[Sequence[Sequence[Sequence[float]]]] = None,
        floor: Optional[float] = None,
    ) -> "Scene":
        """A 2-D cost map: ``grid[j, i]`` is the cost at x_i, y_j (row 0 at the lowest y)
        over ``extent = (x_min, x_max, y_min, y_max)``; ``discs`` are (x, y, radius),
        ``polygons`` lists of (x, y); costs below ``floor`` count as it."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def kind(self) -> str:
        """``flycrane`` or ``costmap``."""
    @property
    def state_names(self) -> List[str]: ...
    @property
    def start(self) -> npt.NDArray[np.float64]: ...
    @property
    def goal(self) -> npt.NDArray[np.float64]: ...
    @property
    def parameters(self) -> Dict[str, Any]:
        """The planner parameters the scene plans with, by table name."""
    @property
    def quantities(self) -> List[Tuple[str, int, str, str]]:
        """(name, width, unit, meaning) of each array ``evaluate`` adds."""
    def check(self) -> Dict[str, Any]:
        """What ``flycrane check`` says: start and goal validity, violations, margins."""
    def inspect(self, q: Sequence[float]) -> Dict[str, Any]:
        """``flycrane inspect``'s JSON at ``q`` as a dict."""
    def evaluate(self, states: npt.ArrayLike) -> Dict[str, npt.NDArray[Any]]:
        """An (M, n) array of states evaluated in parallel: ``valid``, ``cost``,
        ``collides`` and each quantity (a FlyCrane's ``tensions`` (M, 6), ``thrusts``
        (M, 3))."""

@final
class Plan:
    """The result of :func:`plan`."""

    @property
    def solved(self) -> bool: ...
    @property
    def waypoints(self) -> npt.NDArray[np.float64]:
        """The returned path, (N, n), in the CLI's units."""
    @property
    def raw_waypoints(self) -> npt.NDArray[np.float64]:
        """The planner's own path before smoothing."""
    @property
    def metrics(self) -> Dict[str, Any]:
        """The path JSON's ``stats``."""
    @property
    def first_solution(self) -> Optional[Dict[str, Any]]: ...
    @property
    def parameters(self) -> Dict[str, Any]: ...
    @property
    def outcome(self) -> str: ...
    @property
    def progress(self) -> npt.NDArray[np.float64]:
        """(k, 4): time (s), expansions, nodes, best cost, at each fall of the cost."""
    @property
    def state_names(self) -> List[str]: ...
    def trees(self) -> List[Dict[str, npt.NDArray[Any]]]:
        """Per tree: ``states`` (n, dim), ``parents`` (n,) int64 (-1 at the root),
        ``costs`` (n,)."""
    def to_json(self) -> str:
        """The path JSON, as ``flycrane plan --out`` writes it."""
    def save(self, path: _PathLike) -> None:
        """Writes the path JSON to ``path``."""

def plan(
    scene: Scene,
    planner: str = "trrt",
    seed: int = 1,
    max_time: Optional[float] = None,
    smooth: str = "auto",
    threads: int = 1,
    **params: float,
) -> Plan:
    """Plans on ``scene`` as ``flycrane plan`` does; ``params`` by their table names;
    ``threads=N`` races N seeded planners to the first path (``plan --threads N``)."""

def planners() -> List[Tuple[str, str, bool, str]]:
    """(name, label, anytime, what it does) of each planner."""

def parameters() -> List[Tuple[str, str, float, str, str]]:
    """(name, symbol, default, unit, help) of each planner parameter."""

def _bench(
    scenes: List[Scene],
    planners: List[str],
    runs: int,
    max_time: Optional[float],
    out: Optional[str],
    resume: bool,
    smooth: str,
    threads: Optional[int],
    params: Dict[str, float],
) -> Tuple[str, str]: ...
