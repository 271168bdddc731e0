"""TensorBoard figures and histograms of the policy's impedance profile, at each evaluation."""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import Figure

from sb3_vic import plots
from sb3_vic.commands import command_keys
from sb3_vic.evaluation import episode_metrics, rollout
from sb3_vic.plots import plt  # pyplot, after plots selects the offscreen backend

TEXT_FORMATS = ("stdout", "log", "json", "csv")  # a figure or histogram goes to TensorBoard only


class ImpedanceFigureCallback(BaseCallback):
    """Rolls out the current policy once (deterministic) and logs what it does.

    Meant as ``EvalCallback(callback_after_eval=...)``. It logs the robot's first figure
    (:meth:`~sb3_vic.envs.ImpedanceEnv.episode_figures`: the hopper's ``eval/impedance_profile``,
    the arm's ``eval/table_force``) as an image, the robot's metrics of that episode, ``solved``
    and the command's chatter as ``eval_metrics/<name>`` scalars (the hopper's ``landing_ratio``
    among them), and per-joint histograms ``eval/kp_<j>`` and ``eval/q_des_<j>`` of the episode's
    gains (Nm/rad) and targets (rad); for a task-space command ``eval/kx_<i>`` and ``eval/x_des_<i>`` of each
    commanded axis.

    Args:
        env_id: the id to roll out (a fresh env each time).
        env_kwargs: its kwargs.
        seed: the episode's seed, the same at every evaluation so profiles compare.
    """

    def __init__(self, env_id: str, env_kwargs: dict[str, Any] | None = None, seed: int = 0) -> None:
        super().__init__()
        self.env_id, self.env_kwargs, self.seed = env_id, env_kwargs or {}, seed

    def _on_step(self) -> bool:
        episode = rollout(self.model, self.env_id, self.seed, self.env_kwargs,
                          normalizer=self.model.get_vec_normalize_env())
        figures = episode.robot.episode_figures({"policy": episode.infos}, episode.dt)
        name, figure = next(iter(figures.items()))
        for other in list(figures.values())[1:]:  # only the first is logged: the others are closed unseen
            plt.close(other)
        self.logger.record(f"eval/{name.removesuffix('.png')}", Figure(figure, close=True), exclude=TEXT_FORMATS)
        for metric, value in episode_metrics(episode).items():  # the robot's metrics, solved and chatter
            if not metric.startswith(("term/", "return")) and np.isfinite(value):
                self.logger.record(f"eval_metrics/{metric}", value)
        q_des, kp = plots.command_series(episode.infos, measured=False)
        target, stiffness, _, _ = command_keys(episode.infos[0])
        for j in range(kp.shape[1]):
            if np.any(kp[:, j] > 0):
                self.logger.record(f"eval/{stiffness}_{j}", kp[:, j], exclude=TEXT_FORMATS)
                self.logger.record(f"eval/{target}_{j}", q_des[:, j], exclude=TEXT_FORMATS)
        self.logger.dump(self.num_timesteps)
        return True
