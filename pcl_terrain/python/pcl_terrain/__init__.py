"""pcl_terrain on NumPy arrays: the Hough drivable-ground classifier, stepfield blocks, the block map
and Ripple-Down Rules, the texton ground-material classifier, and the tools' readers. Units as in the C++ library and the tools: metres,
degrees for the options (as the tools take them).

    import pcl_terrain
    points = pcl_terrain.load("samples/classify/ramp.pcd")          # (H, W, 3) float32
    record = pcl_terrain.classify(points, sensor_height=0.5, sensor_pitch=20)
    record["class"], record["passable"], record["plane"]["coefficients"]
"""
# Helpers under private names, so that dir(pcl_terrain) and `from pcl_terrain import *` show the
# API alone (__all__ below).
import dataclasses as _dataclasses
import typing as _typing

from ._pcl_terrain import (  # noqa: F401
    DrivingSession,
    HoughClassifier,
    TextonClassifier,
    TraversabilityMap,
    __version__,
    classify,
    classify_file,
    expand_inputs,
    extract_blocks,
    failure_line,
    ground,
    load,
    load_image,
    load_labels,
    shard,
)

__all__ = [
    "Classification",
    "DrivingSession",
    "HoughClassifier",
    "TextonClassifier",
    "TraversabilityMap",
    "__version__",
    "classify",
    "classify_file",
    "expand_inputs",
    "extract_blocks",
    "failure_line",
    "ground",
    "load",
    "load_image",
    "load_labels",
    "shard",
]


@_dataclasses.dataclass
class Classification:
    """A classify/1 record as an object: the same fields as pcl_terrain_classify --json.

    plane["coefficients"] is a x + b y + c z + d = 0 in the robot frame (the floor is 0 0 1 0);
    accumulator (when made by HoughClassifier) is the Hough space, shape (rho_y, rho_x, d).
    """

    status: str
    points: int = 0
    time_ms: float = 0.0
    error: _typing.Optional[str] = None
    terrain_class: _typing.Optional[str] = None
    passable: bool = False
    plane: _typing.Optional[_typing.Dict[str, _typing.Any]] = None
    bin: _typing.Optional[_typing.Dict[str, _typing.Any]] = None
    step_m: _typing.Optional[float] = None
    inclination_deg: _typing.Optional[float] = None
    floor_hits: _typing.Optional[int] = None
    max_hits: _typing.Optional[int] = None
    peak_bins: _typing.Optional[int] = None
    off_plane_share: _typing.Optional[float] = None
    obstacle_by_check: _typing.Optional[bool] = None
    off_plane_is_terrain: _typing.Optional[bool] = None
    drivable_points: _typing.Optional[int] = None
    accumulator: _typing.Any = _dataclasses.field(default=None, repr=False)
    record: _typing.Dict[str, _typing.Any] = _dataclasses.field(default_factory=dict, repr=False)

    @classmethod
    def from_record(cls, record: _typing.Dict[str, _typing.Any]) -> "Classification":
        """Wraps a dict from classify() or HoughClassifier.classify()."""
        known = {k: v for k, v in record.items() if k in cls.__dataclass_fields__ and k != "record"}
        known.pop("class", None)
        return cls(terrain_class=record.get("class"), record=dict(record), **known)
