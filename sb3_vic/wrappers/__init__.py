"""Action parametrisations and the trajectory-tracking reward, as Gymnasium wrappers."""

from sb3_vic.wrappers.cartesian import (
                                      CartesianFixedGain,
                                      CartesianTargets,
                                      CartesianVariableGain,
)
from sb3_vic.wrappers.control import (
                                      TARGET_MAPS,
                                      FixedGainPD,
                                      ImpedanceAction,
                                      PositionTargets,
                                      TorqueControl,
                                      VariableGainPD,
)
from sb3_vic.wrappers.tracking import TrajectoryTrackingReward

__all__ = ["TARGET_MAPS", "CartesianFixedGain", "CartesianTargets", "CartesianVariableGain",
           "FixedGainPD", "ImpedanceAction", "PositionTargets", "TorqueControl",
           "TrajectoryTrackingReward", "VariableGainPD"]
