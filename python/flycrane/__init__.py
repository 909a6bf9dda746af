"""flycrane: plan 6-D manipulation with an aerial towed-cable system from Python.

A FlyCrane is a platform hung from three flying robots by six fixed-length cables
(Manubens, Devaurs, Ros and Cortes, RSS 2013). This package is the planning core of the
``flycrane`` program: load a scene, evaluate configurations by the million, plan with T-RRT
and its anytime successors, benchmark planners, with numpy arrays in and out.

    >>> import flycrane
    >>> scene = flycrane.Scene.builtin("rescue")
    >>> p = flycrane.plan(scene, planner="trrt", seed=1, max_expansions=20000)
    >>> p.solved, p.waypoints.shape[1]
    (True, 9)

A configuration is nine numbers in the order and units of ``flycrane inspect --config``:
x, y, z (m), phi, theta, sigma, a16, a23, a45 (degrees); a cost-map state is x, y.
docs/python.md is the guide.
"""

from __future__ import annotations

import csv
import io
import math
import os
from typing import Any, Iterable, Optional, Sequence, Union

from ._flycrane import (
    Plan,
    Scene,
    SceneError,
    __version__,
    _bench,
    parameters,
    planners,
    plan,
)

__all__ = [
    "Plan",
    "Runs",
    "Scene",
    "SceneError",
    "__version__",
    "bench",
    "parameters",
    "planners",
    "plan",
]

# runs.csv's columns that hold text and whole numbers; the rest are numbers (NaN where empty).
_TEXT = {"scene", "planner"}
_WHOLE = {"seed", "nodes", "expansions"}


def _value(column: str, text: str) -> Any:
    if column in _TEXT:
        return text
    if text in ("true", "false"):
        return text == "true"
    if text == "":
        return math.nan
    if column in _WHOLE:
        return int(text)
    try:
        return float(text)
    except ValueError:
        return text


class Runs(list):
    """The runs of :func:`bench`: one dict per run with the columns of ``runs.csv``.

    ``table`` is Table I (averages over the solved runs) in Markdown; ``csv`` is
    ``runs.csv``'s text.
    """

    table: str
    csv: str

    def to_pandas(self) -> Any:
        """The runs as a ``pandas.DataFrame`` (pandas must be installed)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Runs.to_pandas() needs pandas: pip install pandas") from e
        return pandas.DataFrame(list(self), columns=self._columns)

    _columns: list


def _scenes(scenes: Any) -> list:
    if isinstance(scenes, (Scene, str, os.PathLike)):
        scenes = [scenes]
    return [s if isinstance(s, Scene) else Scene.from_file(os.fspath(s)) for s in scenes]


def bench(
    scenes: Union[Scene, str, "os.PathLike[str]", Iterable[Union[Scene, str, "os.PathLike[str]"]]],
    planners: Union[str, Sequence[str]] = ("trrt",),
    runs: int = 10,
    max_time: Optional[float] = None,
    out: Union[None, str, "os.PathLike[str]"] = None,
    *,
    resume: bool = False,
    smooth: str = "auto",
    threads: Optional[int] = None,
    **params: float,
) -> Runs:
    """Runs every planner on every scene ``runs`` times (seeds 1 to ``runs``), in parallel,
    as ``flycrane bench`` does: one dict per run with the columns of ``runs.csv``.

    ``scenes`` are Scene objects or scene files; ``max_time`` (s) and ``params`` (planner
    parameters by their table names) apply over each scene's own settings. With ``out``,
    each finished run is kept in that folder as ``flycrane bench --out`` keeps it
    (``resume=True``, or ``flycrane bench --resume``, finishes an interrupted one). Ctrl-C
    stops within 0.2 s, keeping the finished runs, and raises KeyboardInterrupt.
    """
    if isinstance(planners, str):
        planners = [planners]
    text, table = _bench(
        _scenes(scenes),
        list(planners),
        runs,
        max_time,
        None if out is None else os.fspath(out),
        resume,
        smooth,
        threads,
        params,
    )
    reader = csv.DictReader(io.StringIO(text))
    result = Runs({k: _value(k, v) for k, v in row.items()} for row in reader)
    result._columns = list(reader.fieldnames or [])
    result.table = table
    result.csv = text
    return result
