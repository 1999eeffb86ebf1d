"""Safety: path length and clearance, a round robot's body clearance and collisions, and the Monte
Carlo of lateral tracking noise.
"""
from . import metrics, montecarlo, robot, safety
from .metrics import (
    Clearance as Clearance,
)
from .metrics import (
    as_path as as_path,
)
from .metrics import (
    clearance as clearance,
)
from .metrics import (
    path_length as path_length,
)
from .montecarlo import (
    PathStatistics as PathStatistics,
)
from .montecarlo import (
    noisy_sorted_clearances as noisy_sorted_clearances,
)
from .montecarlo import (
    normals_needed as normals_needed,
)
from .montecarlo import (
    pairwise_sum as pairwise_sum,
)
from .montecarlo import (
    path_statistics as path_statistics,
)
from .montecarlo import (
    polyline_clearance as polyline_clearance,
)
from .montecarlo import (
    segment_clearances as segment_clearances,
)
from .montecarlo import (
    segment_square_distance as segment_square_distance,
)
from .montecarlo import (
    stable_argsort as stable_argsort,
)
from .montecarlo import (
    unit_normals as unit_normals,
)
from .robot import (
    CONTACT_TOL as CONTACT_TOL,
)
from .robot import (
    TURTLEBOT3_BURGER as TURTLEBOT3_BURGER,
)
from .robot import (
    TURTLEBOT3_WAFFLE as TURTLEBOT3_WAFFLE,
)
from .robot import (
    CollisionEstimate as CollisionEstimate,
)
from .robot import (
    DiscRobot as DiscRobot,
)
from .robot import (
    body_clearance as body_clearance,
)
from .robot import (
    collides as collides,
)
from .robot import (
    collision_probability as collision_probability,
)
from .robot import (
    noisy_clearances as noisy_clearances,
)
from .robot import (
    noisy_polyline_clearances as noisy_polyline_clearances,
)
from .robot import (
    polyline_body_clearance as polyline_body_clearance,
)
from .robot import (
    wilson_interval as wilson_interval,
)

__all__ = [
    "CONTACT_TOL",
    "TURTLEBOT3_BURGER",
    "TURTLEBOT3_WAFFLE",
    "Clearance",
    "CollisionEstimate",
    "DiscRobot",
    "PathStatistics",
    "as_path",
    "body_clearance",
    "clearance",
    "collides",
    "collision_probability",
    "metrics",
    "montecarlo",
    "noisy_clearances",
    "noisy_polyline_clearances",
    "noisy_sorted_clearances",
    "normals_needed",
    "pairwise_sum",
    "path_length",
    "path_statistics",
    "polyline_body_clearance",
    "polyline_clearance",
    "robot",
    "safety",
    "segment_clearances",
    "segment_square_distance",
    "stable_argsort",
    "unit_normals",
    "wilson_interval",
]
