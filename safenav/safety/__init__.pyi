"""Safety: path length and clearance, a round robot's body clearance and collisions, and the Monte
Carlo of lateral tracking noise.
"""
from . import safety, metrics, montecarlo, robot
from .metrics import (
    Clearance as Clearance,
    as_path as as_path,
    clearance as clearance,
    path_length as path_length,
)
from .montecarlo import (
    PathStatistics as PathStatistics,
    noisy_sorted_clearances as noisy_sorted_clearances,
    normals_needed as normals_needed,
    pairwise_sum as pairwise_sum,
    path_statistics as path_statistics,
    polyline_clearance as polyline_clearance,
    segment_clearances as segment_clearances,
    segment_square_distance as segment_square_distance,
    stable_argsort as stable_argsort,
    unit_normals as unit_normals,
)
from .robot import (
    CONTACT_TOL as CONTACT_TOL,
    CollisionEstimate as CollisionEstimate,
    DiscRobot as DiscRobot,
    TURTLEBOT3_BURGER as TURTLEBOT3_BURGER,
    TURTLEBOT3_WAFFLE as TURTLEBOT3_WAFFLE,
    body_clearance as body_clearance,
    collides as collides,
    collision_probability as collision_probability,
    noisy_clearances as noisy_clearances,
    noisy_polyline_clearances as noisy_polyline_clearances,
    polyline_body_clearance as polyline_body_clearance,
    wilson_interval as wilson_interval,
)

__all__ = [
    "metrics",
    "montecarlo",
    "robot",
    "safety",
    "CONTACT_TOL",
    "Clearance",
    "CollisionEstimate",
    "DiscRobot",
    "PathStatistics",
    "TURTLEBOT3_BURGER",
    "TURTLEBOT3_WAFFLE",
    "as_path",
    "body_clearance",
    "clearance",
    "collides",
    "collision_probability",
    "noisy_clearances",
    "noisy_polyline_clearances",
    "noisy_sorted_clearances",
    "normals_needed",
    "pairwise_sum",
    "path_length",
    "path_statistics",
    "polyline_body_clearance",
    "polyline_clearance",
    "segment_clearances",
    "segment_square_distance",
    "stable_argsort",
    "unit_normals",
    "wilson_interval",
]
