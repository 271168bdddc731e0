"""Action parametrisations and the trajectory-tracking reward, as Gymnasium wrappers."""

from sb3_vic.wrappers.control import DEFAULT_DAMPING, FixedGainPD, ImpedanceAction, TorqueControl, VariableGainPD
from sb3_vic.wrappers.tracking import TrajectoryTrackingReward

__all__ = ["DEFAULT_DAMPING", "FixedGainPD", "ImpedanceAction", "TorqueControl", "TrajectoryTrackingReward",
           "VariableGainPD"]
