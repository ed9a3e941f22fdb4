# Type stubs of the pcl_terrain module. Units: metres; options in the tools' units (degrees for angles).
import os
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
__all__: List[str]

# A file argument: str or os.PathLike (pathlib.Path).
_Path = Union[str, os.PathLike[str]]

def load(path: _Path) -> npt.NDArray[np.float32]:
    """(N, 3) float32 points [m], or (H, W, 3) for an organised cloud; ValueError('FILE: reason')."""
def load_labels(path: _Path) -> npt.NDArray[np.int32]:
    """A NumPy int32 label file as an int32 array."""
def expand_inputs(inputs: Sequence[_Path], extensions: Sequence[str] = ...) -> Tuple[List[str], List[Tuple[str, str]]]:
    """(files, [(argument, reason)]), directories recursively in name order, as the tools expand them."""
def failure_line(file: str, error: str, schema: str = ...) -> str:
    """{"schema", "file", "status": "error", "error"} as the JSON line every tool prints."""
def shard(files: Sequence[_Path], spec: str) -> List[str]:
    """The files of shard 'k/N' (files k, k+N, ...), as --shard k/N."""
def classify(points: npt.NDArray[Any], **options: Any) -> Dict[str, Any]:
    """The classify/1 record of an (N, 3)/(N, 4)/(H, W, 3) float32/float64 array (sensor frame [m]).
    options: the tool's long options with '-' as '_' (sensor_height=0.5 [m], sensor_pitch=20 [deg], ...)."""
def classify_file(path: _Path, **options: Any) -> str:
    """The exact JSON line pcl_terrain_classify --json prints for the file."""
def ground(points: npt.NDArray[Any], **options: Any) -> Dict[str, Any]:
    """The ground/1 record plus 'labels' (uint8, 1 ground, the input's order and shape) and 'grid'
    (cells holding points: x, y, z [m, robot frame], class, passable, step [m], incline_deg,
    roughness [m], points, ground_points, class_names). options: pcl_terrain_ground's long options."""
def extract_blocks(points: npt.NDArray[Any], **options: Any) -> Dict[str, Any]:
    """Stepfield grids, blocks (robot frame [m]) and heightfield, with pcl_terrain_stepfield's options."""

class TraversabilityMap:
    """Elevation / obstacle / cost layers fused over a drive. Keywords: TraversabilityMapSettings'
    fields (resolution=0.2 [m], rolling=False, window_size=100 [m], min_x=-50 ... max_y=50 [m], ...).
    Layers: read-only float32 (rows, cols) views of the map's memory (no copy), row 0 = lowest y,
    NaN unknown; rolling maps are in ring order (start_index) until unroll_window()."""
    def __init__(self, **settings: Any) -> None: ...
    def integrate(self, points: npt.NDArray[Any], labels: npt.NDArray[Any],
                  pose: Optional[npt.NDArray[np.float64]] = ..., time: Optional[float] = ...) -> Dict[str, Any]:
        """Fuse a scan: points (N, 3) sensor frame [m], labels (N,) 1 ground, pose 4x4 map_from_sensor."""
    def unroll_window(self) -> None: ...
    def write_map_server(self, pgm: str, yaml: str) -> None: ...
    def write_geotiff(self, path: str, crs_wkt: str = ...) -> None: ...
    def write_cells_pcd(self, path: str) -> None: ...
    resolution: float
    shape: Tuple[int, int]
    origin: Tuple[float, float]
    start_index: Tuple[int, int]
    layer_names: List[str]
    elevation: npt.NDArray[np.float32]
    variance: npt.NDArray[np.float32]
    count: npt.NDArray[np.float32]
    max_height: npt.NDArray[np.float32]
    obstacle_height: npt.NDArray[np.float32]
    slope: npt.NDArray[np.float32]
    step: npt.NDArray[np.float32]
    roughness: npt.NDArray[np.float32]
    cell_class: npt.NDArray[np.float32]
    cost: npt.NDArray[np.float32]
    last_seen: npt.NDArray[np.float32]
    obstacle_evidence: npt.NDArray[np.float32]
    driven: npt.NDArray[np.float32]

class HoughClassifier:
    def __init__(self, **options: Any) -> None: ...
    def classify(self, points: npt.NDArray[Any]) -> Dict[str, Any]:
        """classify/1 record plus 'accumulator' (uint32 (rho_y, rho_x, d), a view) and its axes [deg, m]."""
    def plane_inliers(self, points: npt.NDArray[Any], max_distance: float = ...) -> npt.NDArray[np.int64]:
        """Indices within max_distance [m] of the refined winning plane."""

def load_image(path: _Path) -> npt.NDArray[np.float32]:
    """A PNG/JPEG as (H, W, 3) float32 R, G, B in [0, 1], as pcl_terrain_texton reads it."""

# An image: (H, W) gray or (H, W, 3|4) RGB(A), uint8 or float in [0, 1]; a sample: an image or a
# list of images (views of one patch of ground).
class TextonClassifier:
    def __init__(self, **options: Any) -> None:
        """pcl_terrain_texton train's options, '-' as '_' (preset, bank, colour, textons, max_side [px], ...)."""
    @staticmethod
    def load(path: _Path) -> "TextonClassifier":
        """A model file of pcl_terrain_texton train or save()."""
    def train(self, samples: Sequence[Any], labels: Sequence[str]) -> None: ...
    def classify(self, image: Any) -> Dict[str, Any]:
        """texton-classify/1 fields: schema, label, best_distance, second_label, second_distance, distance."""
    def texton_map(self, image: npt.NDArray[Any]) -> npt.NDArray[np.int32]:
        """Nearest texton per pixel, (h, w) after --downsample."""
    def save(self, path: _Path) -> None: ...
    @property
    def trained(self) -> bool: ...
    @property
    def classes(self) -> List[str]: ...
    @property
    def params(self) -> Dict[str, Any]: ...

class DrivingSession:
    def __init__(self, detectors: _Path = ..., rules: _Path = ..., **options: Any) -> None: ...
    def process(self, points: npt.NDArray[Any], roll_deg: float = ..., pitch_deg: float = ...) -> Dict[str, Any]:
        """action, rule_path, features, blocks, map_blocks, motion (dx, dy [m], dyaw [deg]), motion_status."""
    @property
    def map_blocks(self) -> List[Dict[str, Any]]: ...
    def rules_text(self) -> str: ...

@dataclass
class Classification:
    status: str
    points: int
    time_ms: float
    error: Optional[str]
    terrain_class: Optional[str]
    passable: bool
    plane: Optional[Dict[str, Any]]
    bin: Optional[Dict[str, Any]]
    step_m: Optional[float]
    inclination_deg: Optional[float]
    floor_hits: Optional[int]
    max_hits: Optional[int]
    peak_bins: Optional[int]
    off_plane_share: Optional[float]
    obstacle_by_check: Optional[bool]
    off_plane_is_terrain: Optional[bool]
    drivable_points: Optional[int]
    accumulator: Any
    record: Dict[str, Any]
    @classmethod
    def from_record(cls, record: Dict[str, Any]) -> "Classification": ...
