"""Safety: path length and clearance, a round robot's body clearance and collisions, and the Monte
Carlo of lateral tracking noise.
"""

from . import metrics, montecarlo, robot
from .metrics import Clearance, clearance, path_length
from .robot import (
    TURTLEBOT3_BURGER,
    TURTLEBOT3_WAFFLE,
    CollisionEstimate,
    DiscRobot,
    body_clearance,
    collides,
    collision_probability,
    wilson_interval,
)

__all__ = [
    "TURTLEBOT3_BURGER",
    "TURTLEBOT3_WAFFLE",
    "Clearance",
    "CollisionEstimate",
    "DiscRobot",
    "body_clearance",
    "clearance",
    "collides",
    "collision_probability",
    "metrics",
    "montecarlo",
    "path_length",
    "robot",
    "wilson_interval",
]
