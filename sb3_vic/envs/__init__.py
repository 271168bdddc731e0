"""PyBullet robots driven by a joint-impedance command."""

from sb3_vic.envs.base import ImpedanceEnv
from sb3_vic.envs.hopper import HopperEnv
from sb3_vic.envs.kuka_circle import KukaCircleEnv

__all__ = ["HopperEnv", "ImpedanceEnv", "KukaCircleEnv"]
