"""chores simulator: a PyBullet kitchen with a B21-like robot, perception, processes, faults."""
from __future__ import annotations

from .faults import FaultProfile, FaultProfileError
from .geometry import GeometryOracle
from .goals import Failure, GoalHandle, GoalStatus
from .sim import Sim
from .values import InjectedFault, Percept, Pose, Pose2D, RobotState
from .world import WorldError

__all__ = ["Failure", "FaultProfile", "FaultProfileError", "GeometryOracle", "GoalHandle",
           "GoalStatus", "InjectedFault", "Percept", "Pose", "Pose2D", "RobotState", "Sim", "WorldError"]
