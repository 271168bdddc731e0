"""Every private name of SB3 and SBX that grouped seeds (:mod:`sb3_vic.groups`) use, in one place.

:mod:`sb3_vic.groups` drives SB3's learn loop one env step at a time and batches SBX's jitted update across seeds,
which no public API offers. Each private attribute or method it needs is reached through one function here, and
``tests/test_sbx_internals.py`` checks each against the installed SB3 and SBX, so that a release that renames or
re-signs one fails there, by name, rather than training wrong. sbx-rl is bounded to the releases those tests pass on
(:data:`sb3_vic.groups.SBX_SUPPORTED`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

#: the parameters of SBX's ``TD3._train`` and ``SAC._train`` (a static, jitted method), in order: what
#: :func:`train_step` is called with
TD3_TRAIN_PARAMETERS = ("tau", "gradient_steps", "data", "policy_delay", "policy_delay_offset", "target_policy_noise",
                        "target_noise_clip", "qf_state", "actor_state", "key")
SAC_TRAIN_PARAMETERS = ("tau", "target_entropy", "gradient_steps", "data", "policy_delay", "policy_delay_offset",
                        "qf_state", "actor_state", "ent_coef_state", "key")


def last_observation(model: OffPolicyAlgorithm) -> Any:
    """SB3's ``_last_obs``: the observation the next env step acts on, ``(n_envs, obs_dim)``."""
    return model._last_obs


def updates_done(model: OffPolicyAlgorithm) -> int:
    """SB3's ``_n_updates``: the gradient steps taken so far (SBX's TD3 reads it for the policy-delay phase)."""
    return model._n_updates


def count_updates(model: OffPolicyAlgorithm, gradient_steps: int) -> int:
    """Add ``gradient_steps`` to ``_n_updates``, as SBX's ``train`` does after its update; the new count."""
    model._n_updates += gradient_steps
    return model._n_updates


def progress_remaining(model: OffPolicyAlgorithm) -> float:
    """SB3's ``_current_progress_remaining`` (1 at the start, 0 at the budget), which learning-rate schedules read."""
    return model._current_progress_remaining


def replay_normalizer(model: OffPolicyAlgorithm) -> Any:
    """SB3's ``_vec_normalize_env`` (None without ``normalize``), which the replay buffer's ``sample`` takes."""
    return model._vec_normalize_env


def setup_learn(model: OffPolicyAlgorithm, total_timesteps: int, callback: BaseCallback,
                reset_num_timesteps: bool) -> tuple[int, BaseCallback]:
    """SB3's ``_setup_learn``: what ``learn`` does before its loop (the logger, the callback, the first reset);
    returns the total steps and the set-up callback."""
    return model._setup_learn(total_timesteps, callback, reset_num_timesteps=reset_num_timesteps)


def train_step(algorithm: type) -> Callable[..., Any]:
    """SBX's ``_train`` of ``algorithm`` (TD3, DDPG or SAC): the jitted update on explicit train states, with the
    parameters :data:`TD3_TRAIN_PARAMETERS` or :data:`SAC_TRAIN_PARAMETERS`; it returns the new states and the
    losses."""
    return algorithm._train


@contextmanager
def answering_predict(model: OffPolicyAlgorithm, action: np.ndarray | None) -> Iterator[None]:
    """``model.predict`` answers its first exploring call for :func:`last_observation` with ``action`` (the group's
    batched one) and every other call as usual (an evaluation inside the same step predicts deterministically): SB3's
    ``collect_rollouts`` then steps with the group's action. It replaces ``predict`` on the instance for the block."""
    if action is None:
        yield
        return
    original = model.predict

    def predict(observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False) -> Any:
        if not deterministic and observation is last_observation(model):
            del model.predict
            return action, state
        return original(observation, state, episode_start, deterministic)

    model.predict = predict
    try:
        yield
    finally:
        vars(model).pop("predict", None)
