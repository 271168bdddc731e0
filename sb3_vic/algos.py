"""The learners: SB3's and sb3_contrib's PyTorch classes, or SBX's JAX ones, by name, and each task's default."""

from __future__ import annotations

import importlib.util

from sb3_contrib import TQC, CrossQ
from stable_baselines3 import DDPG, SAC, TD3
from stable_baselines3.common.base_class import BaseAlgorithm

from sb3_vic.config import ALGOS, ConfigError
from sb3_vic.registration import robot_class, variant_of

BACKENDS = ("sb3", "sbx")
SB3_CLASSES: dict[str, type[BaseAlgorithm]] = {"ddpg": DDPG, "td3": TD3, "sac": SAC, "tqc": TQC, "crossq": CrossQ}


def algo_class(algo: str, backend: str = "sb3") -> type[BaseAlgorithm]:
    """SB3's or sb3_contrib's (PyTorch) or SBX's (JAX, ``pip install "sb3_vic[sbx]"``) class for ``algo``."""
    if algo not in ALGOS:
        raise ConfigError(f"unknown algorithm {algo!r}; choose one of {', '.join(ALGOS)}")
    if backend not in BACKENDS:
        raise ConfigError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    if backend == "sbx":
        try:
            import sbx
        except ImportError:
            raise ConfigError('--backend sbx needs SBX and JAX: pip install "sb3_vic[sbx]"') from None
        return {"ddpg": sbx.DDPG, "td3": sbx.TD3, "sac": sbx.SAC, "tqc": sbx.TQC, "crossq": sbx.CrossQ}[algo]
    return SB3_CLASSES[algo]


def default_algo(env_id: str) -> tuple[str, str]:
    """The recommended learner of ``env_id``'s robot and the reason, e.g. ``("td3", "the default for Hopper")``."""
    task = variant_of(env_id)[0]
    return robot_class(env_id).default_algo, f"the default for {task}"


def sbx_installed() -> bool:
    """Whether SBX (and so JAX) can be imported."""
    return importlib.util.find_spec("sbx") is not None


def default_backend(env_id: str) -> tuple[str, str]:
    """The backend for ``env_id`` when none is given, and why: the robot's ``default_backend``, or SB3 with
    the command that installs SBX when the robot's is SBX and SBX is not installed."""
    task, backend = variant_of(env_id)[0], robot_class(env_id).default_backend
    if backend == "sbx" and not sbx_installed():
        return "sb3", (f"the default for {task} is sbx (JAX, about 2x faster here), which is not installed; "
                       'pip install "sb3_vic[sbx]" to use it')
    return backend, f"the default for {task}"
