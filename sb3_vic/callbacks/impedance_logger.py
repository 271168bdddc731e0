"""TensorBoard logging of what an impedance policy does, episode by episode."""

from __future__ import annotations

from collections import defaultdict

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from sb3_vic.commands import command_keys


class ImpedanceLoggerCallback(BaseCallback):
    """Logs per-episode reward terms and gain/target statistics from the envs' ``info``.

    At the end of each training episode it records (averaged over the episodes between two
    of SB3's log dumps):

    - ``reward_terms/<name>``: the episode's sum of each term of ``info["reward_terms"]``;
    - ``impedance/kp_mean_<j>``, ``impedance/kp_max_<j>``: stiffness of joint ``j`` (Nm/rad);
    - ``impedance/kd_mean_<j>``: damping of joint ``j`` (Nm s/rad);
    - ``impedance/target_error_<j>``: mean ``|q_des - q|`` of joint ``j`` (rad), for
      parametrisations with desired positions;
    - for a task-space command, ``impedance/kx_mean_<i>``, ``impedance/kx_max_<i>``, ``impedance/dx_mean_<i>``
      and ``impedance/target_error_<i>`` (``|x_des - x|``) of each commanded task axis ``i``;
    - ``impedance/tau_abs_mean_<j>``: mean ``|tau|`` (Nm);
    - ``contact/peak_force``: the episode's peak contact force (N), where the env reports one;
    - ``rollout/diverged_fraction``: the fraction of episodes truncated by a diverged simulation.
    """

    def _init_callback(self) -> None:
        self._episodes = [defaultdict(list) for _ in range(self.training_env.num_envs)]

    def _on_step(self) -> bool:
        for i, (info, done) in enumerate(zip(self.locals["infos"], self.locals["dones"])):
            episode = self._episodes[i]
            for name, value in info.get("reward_terms", {}).items():
                episode[f"reward_terms/{name}"].append(value)
            if "tau" in info:
                keys = command_keys(info)
                columns = info.get("commanded_axes", slice(None))
                for role, key in zip(("target", "stiffness", "damping", "measured"), keys):
                    episode[role].append(info[key][columns])
                episode["tau"].append(info["tau"])
                episode["names"] = keys
            if "contact_force" in info:
                episode["contact_force"].append(info["contact_force"])
            if done:
                self.logger.record_mean("rollout/diverged_fraction", float(info.get("diverged", False)))
                self._record(episode)
                self._episodes[i] = defaultdict(list)
        return True

    def _record(self, episode: dict[str, list]) -> None:
        for name, values in episode.items():
            if name.startswith("reward_terms/"):
                self.logger.record_mean(name, float(np.sum(values)))
        if "tau" not in episode:
            return
        kp, kd, tau = (np.asarray(episode[k]) for k in ("stiffness", "damping", "tau"))
        error = np.abs(np.asarray(episode["target"]) - np.asarray(episode["measured"]))
        has_targets = bool(np.any(kp > 0))
        _, stiffness, damping, _ = episode["names"]
        for j in range(tau.shape[1]):
            self.logger.record_mean(f"impedance/tau_abs_mean_{j}", float(np.abs(tau[:, j]).mean()))
        for j in range(kp.shape[1] if has_targets else 0):
            self.logger.record_mean(f"impedance/{stiffness}_mean_{j}", float(kp[:, j].mean()))
            self.logger.record_mean(f"impedance/{stiffness}_max_{j}", float(kp[:, j].max()))
            self.logger.record_mean(f"impedance/{damping}_mean_{j}", float(kd[:, j].mean()))
            self.logger.record_mean(f"impedance/target_error_{j}", float(error[:, j].mean()))
        if episode.get("contact_force"):
            self.logger.record_mean("contact/peak_force", float(np.max(episode["contact_force"])))
