"""PyBullet robots driven by a joint-impedance command."""

from sb3_vic.envs.base import ImpedanceEnv
from sb3_vic.envs.hopper import HopperEnv
from sb3_vic.envs.kuka_circle import KukaCircleEnv
from sb3_vic.envs.panda_circle import PandaCircleEnv

__all__ = ["HopperEnv", "ImpedanceEnv", "KukaCircleEnv", "PandaCircleEnv"]
