"""SB3's TD3 (and DDPG) MLP policy with a cheaper train/eval switch: the same computation, bit for bit."""

from __future__ import annotations

from typing import Any

from stable_baselines3.td3.policies import TD3Policy
from torch import nn


class MlpPolicy(TD3Policy):
    """SB3's TD3 ``MlpPolicy``, whose :meth:`set_training_mode` sets the ``training`` flag of
    each actor and critic module directly instead of recursing through ``nn.Module.train``.

    SB3 switches the mode three times per env step (collecting, predicting, training). For a
    TD3 policy of 51 modules the recursion cost about 54 us each time, 5% of a training step
    with [64, 64] networks on the 2-core CI machine (docs/BENCHMARKS.md). Modules that override
    ``train`` keep SB3's recursion.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        modules = [*self.actor.modules(), *self.critic.modules()]
        plain = all(type(module).train is nn.Module.train for module in modules)
        self._mode_modules = modules if plain else None

    def set_training_mode(self, mode: bool) -> None:
        if self._mode_modules is None:
            super().set_training_mode(mode)
            return
        for module in self._mode_modules:
            module.training = mode
        self.training = mode
