"""A top-down putting green simulated with pymunk, in four modules.

The lecture's running example is learning golf; this package makes it literal.

* :mod:`~ilcourse.sim.golf.courses` -- a :class:`Course` is data (size, tee,
  hole, cushions, sand, water, slopes); the named :data:`COURSES`;
* :mod:`~ilcourse.sim.golf.physics` -- :func:`simulate_shots` plays many shots
  at once in one pymunk space, with optional :class:`ShotNoise`;
* :mod:`~ilcourse.sim.golf.env` -- :class:`Golf`, the Gymnasium environment
  (one action per stroke), and :func:`play_hole`;
* :mod:`~ilcourse.sim.golf.model` -- :func:`model_shots`, the same rules in NumPy,
  the fast model the planners predict their candidate shots with;
* :mod:`~ilcourse.sim.golf.planner` -- :class:`ShotPlanner`, the shot search every
  planner shares, and :class:`GolfExpert`, the teacher who
  answers "what would you play from here?" for any ball position, and
  :func:`golf_demonstrations`, its play as :class:`ilcourse.mdp.Trajectory` objects.

The tabular bridge (a course as a :class:`~ilcourse.mdp.TabularMDP`) is
:mod:`ilcourse.sim.tabular`; matplotlib drawings are in :mod:`ilcourse.sim.render`.
"""

from .courses import (
    BALL_RADIUS,
    COURSES,
    DECEL_GREEN,
    DECEL_SAND,
    HOLE_RADIUS,
    MAX_SLOPE,
    RASTER,
    WALL_RADIUS,
    Course,
    Slope,
    course_names,
    get_course,
)
from .env import WATER_PENALTY, Golf, course_image, play_hole, play_holes
from .model import model_shots
from .physics import (
    CAPTURE_SPEED,
    DT,
    HOLED,
    MAX_POWER,
    MIN_POWER,
    STOPPED,
    WATER,
    ShotNoise,
    ShotResult,
    check_shots,
    simulate_shots,
)
from .planner import MODELS, GolfExpert, ShotPlanner, golf_demonstrations

__all__ = [
    "BALL_RADIUS",
    "HOLE_RADIUS",
    "WALL_RADIUS",
    "CAPTURE_SPEED",
    "DECEL_GREEN",
    "DECEL_SAND",
    "MAX_SLOPE",
    "RASTER",
    "DT",
    "MIN_POWER",
    "MAX_POWER",
    "WATER_PENALTY",
    "HOLED",
    "STOPPED",
    "WATER",
    "Slope",
    "Course",
    "ShotNoise",
    "ShotResult",
    "COURSES",
    "course_names",
    "get_course",
    "check_shots",
    "simulate_shots",
    "model_shots",
    "Golf",
    "course_image",
    "play_hole",
    "play_holes",
    "MODELS",
    "ShotPlanner",
    "GolfExpert",
    "golf_demonstrations",
]
