"""Several seeds of one config trained in one process, in lockstep: ``python -m sb3_vic.train --seeds 0-9``.

Each seed is an ordinary SBX model with its own envs, replay buffer, logger, callbacks and run folder
(:func:`sb3_vic.training.open_run`), so it writes everything a single run writes and its files load
like any other run's. What the seeds share is the arithmetic of a training step:

- **one actor call** for all seeds' observations: the seeds' actor parameters and observations are
  stacked and SBX's own actor is applied under ``jax.vmap`` (SAC's exploration keys are split inside
  the same call, as SBX's ``reset_noise`` splits them);
- **one update** for all seeds: SBX's own jitted ``_train`` (TD3, DDPG, SAC) under ``jax.vmap``, on
  the seeds' stacked train states, batches and keys.

Everything else of a step is SB3's own code, run per seed: its ``collect_rollouts`` (with the
batched action handed to ``_sample_action`` through a one-shot ``predict``), the replay buffer's
``sample``, the learning-rate schedule and the logging. Global NumPy randomness (action noise, replay
sampling) is swapped per seed, so that each seed draws what it would draw alone. What differs from a
seed trained alone is only the floating-point order of a batched matrix product; see
``docs/training.md`` ("many seeds in one process") for what was measured.

Three things had to change around SBX, none inside it. The seeds' train states are stacked once and kept
stacked while the group trains, and written back into each model only before something reads them (an
evaluation, a checkpoint, the end: :class:`SyncFromGroup`): passing each seed's ~60 arrays in and out of one
jitted call cost 3.8 ms of dispatch for 10 seeds against 7 ms of update. The seeds' pytrees differ in
static fields (their optimiser and apply function are distinct objects, the same functions), so they are
stacked leaf by leaf and rebuilt with each seed's own structure. And SB3's ``learn`` loop is driven by
:func:`learn_in_lockstep`, one env step of every seed at a time, with SB3's ``collect_rollouts`` asked for
one step at a time (``train_freq`` of N steps trains every N steps, as SB3's loop does).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator, Sequence
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, EvalCallback
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.type_aliases import TrainFreq, TrainFrequencyUnit

from sb3_vic.config import ConfigError
from sb3_vic.sbx_internals import (
    answering_predict,
    count_updates,
    last_observation,
    progress_remaining,
    replay_normalizer,
    setup_learn,
    train_step,
    updates_done,
)
from sb3_vic.signals import stopping_on_signals

#: (algo, backend) pairs that train in groups: SBX's learners whose ``_train`` is grouped here
GROUPABLE = (("td3", "sbx"), ("ddpg", "sbx"), ("sac", "sbx"))
#: the share of the memory available now that a group's replay buffers may take
MEMORY_SHARE = 0.8
#: the SBX releases this module is tested on (it calls SBX's private ``_train`` and SB3's learn-loop internals, which a
#: minor release may change): ``[low, high)``, as pyproject.toml's ``sbx-rl`` bound
SBX_SUPPORTED = ("0.28", "0.29")


def parse_seeds(words: Sequence[str]) -> list[int]:
    """``["0", "1", "5-7"]`` -> ``[0, 1, 5, 6, 7]``; ConfigError on an empty list, a bad word or a repeat."""
    seeds: list[int] = []
    for word in words:
        match = re.fullmatch(r"(\d+)(?:-(\d+))?", word)
        if match is None or (match[2] is not None and int(match[2]) < int(match[1])):
            raise ConfigError(f"--seeds takes non-negative integers and ranges FIRST-LAST with FIRST <= LAST, "
                              f"e.g. 0 1 2 or 0-9; got {word!r}")
        seeds += range(int(match[1]), int(match[2] or match[1]) + 1)
    if not seeds:
        raise ConfigError("--seeds needs at least one seed, e.g. --seeds 0-9")
    repeated = sorted({s for s in seeds if seeds.count(s) > 1})
    if repeated:
        raise ConfigError(f"--seeds names seed {', '.join(map(str, repeated))} more than once: each seed is one run")
    return seeds


def groupable_learners() -> str:
    """:data:`GROUPABLE` for an error message: ``"td3 on sbx, ddpg on sbx, sac on sbx"``."""
    return ", ".join(f"{algo} on {backend}" for algo, backend in GROUPABLE)


def check_groupable(algo: str, backend: str, asked_by: str = "--seeds", undo: str = "drop --seeds") -> None:
    """ConfigError unless ``algo`` on ``backend`` trains seeds in one process (:data:`GROUPABLE`).

    asked_by: the setting that groups seeds, to begin the message; undo: how to train them one a process,
    the message's last way out (the first is the backend or the learners that can group)."""
    if (algo, backend) not in GROUPABLE:
        algos = sorted({a for a, b in GROUPABLE if b == backend})
        change = (f"use {' or '.join(algos)}" if algos
                  else 'use backend sbx (pip install "sb3_vic[sbx]")')
        raise ConfigError(f"{asked_by} asks for seeds trained in one process, which only "
                          f"{groupable_learners()} can do, not {algo} on {backend}: {change}, or {undo}")
    check_sbx_version(sbx_version(), asked_by, undo)


def sbx_version() -> str | None:
    """The installed sbx-rl's version, or None without it."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("sbx-rl")
    except PackageNotFoundError:
        return None


def check_sbx_version(installed: str | None, asked_by: str = "--seeds", undo: str = "drop --seeds") -> None:
    """ConfigError unless ``installed`` lies in :data:`SBX_SUPPORTED` (None: not installed)."""
    low, high = SBX_SUPPORTED
    bound = f"sbx-rl>={low},<{high}"
    if installed is None:
        raise ConfigError(f"{asked_by} trains on SBX, which is not installed: pip install '{bound}', or {undo}")

    def key(text: str) -> tuple[int, ...]:
        return tuple(int(part) for part in re.findall(r"\d+", text)[:3])

    if not key(low) <= key(installed) < key(high):
        raise ConfigError(f"{asked_by} needs {bound}, the SBX releases sb3_vic.groups is tested on (it uses SBX's "
                          f"private training step), but sbx-rl {installed} is installed: pip install '{bound}', or "
                          f"{undo}")


def check_memory(per_seed_bytes: int, n_seeds: int, available_bytes: int) -> None:
    """ConfigError if ``n_seeds`` replay buffers of ``per_seed_bytes`` exceed :data:`MEMORY_SHARE` of the
    memory available, naming the estimate and the largest group that fits."""
    need, room = per_seed_bytes * n_seeds, int(available_bytes * MEMORY_SHARE)
    if need > room:
        raise ConfigError(f"a group of {n_seeds} seeds needs about {need / 2**30:.1f} GiB for its replay buffers "
                          f"({per_seed_bytes / 2**20:.0f} MiB a seed) and {room / 2**30:.1f} GiB may be used "
                          f"({MEMORY_SHARE:.0%} of the memory available); at most {max(room // per_seed_bytes, 0)} "
                          "seeds fit: use fewer --seeds a process, or a smaller buffer_size")


@contextmanager
def numpy_random(state: list) -> Iterator[None]:
    """Run a block with NumPy's global random state set to ``state[0]``, and store the state it leaves."""
    np.random.set_state(state[0])
    try:
        yield
    finally:
        state[0] = np.random.get_state()


#: the train states SBX's ``_train`` carries, as (owner, attribute), in its argument order
TD3_STATES = (("policy", "qf_state"), ("policy", "actor_state"), ("model", "key"))
SAC_STATES = (("policy", "qf_state"), ("policy", "actor_state"), ("model", "ent_coef_state"), ("model", "key"))


class Group:
    """The train states of K SBX models of one config, stacked along a leading axis of K, and the batched
    calls on them: one actor call for all K observations, one ``_train`` for all K batches.

    The stacked states are the master copy while the group trains; :meth:`sync` writes seed k's back
    into its model (before anything reads them: an evaluation, a checkpoint, the end)."""

    def __init__(self, models: list[OffPolicyAlgorithm]) -> None:
        import jax

        self.models = models
        self.sac = hasattr(models[0], "ent_coef_state")
        self.names = SAC_STATES if self.sac else TD3_STATES
        own = [self._read(model) for model in models]
        self.treedefs = [jax.tree.structure(states) for states in own]  # each seed keeps its static fields
        self.states = _stack(own)
        self.explore_keys = _stack([model.policy.key for model in models]) if self.sac else None
        self.synced = [True] * len(models)
        policy = models[0].policy
        self._act = jax.jit(_act_fn(policy.actor_state.apply_fn, self.sac))
        self._updates: dict[tuple, Callable] = {}

    def _read(self, model: OffPolicyAlgorithm) -> tuple:
        return tuple(getattr(model.policy if owner == "policy" else model, name) for owner, name in self.names)

    def actions(self, acting: np.ndarray) -> np.ndarray:
        """Every seed's exploring action for its ``_last_obs``, shape (K, n_envs, action dim), as SBX's
        ``predict(obs, deterministic=False)`` gives it (before SB3 adds action noise); only the ``acting``
        seeds (a mask of K) advance their exploration keys."""
        observations = np.stack([model.policy.prepare_obs(last_observation(model))[0] for model in self.models])
        actions, self.explore_keys = self._act(self.states[1].params, observations, self.explore_keys, acting)
        policy = self.models[0].policy
        actions = np.asarray(actions)
        if policy.squash_output:
            return policy.unscale_action(np.clip(actions, -1, 1))
        return np.clip(actions, policy.action_space.low, policy.action_space.high)

    def update(self, training: np.ndarray, batches: list[Any], gradient_steps: int) -> None:
        """One ``train(gradient_steps)`` of each ``training`` seed (a mask of K) on its batch (None for the
        others), as SBX's ``train`` does it; seeds whose ``_train`` takes other compile-time constants
        (a policy-delay phase of their own, after a resume) are updated in calls of their own."""
        template = next(batch for batch in batches if batch is not None)
        if self.sac:
            self._schedule_learning_rates(training)
        by_static: dict[tuple, list[int]] = {}
        for k in np.flatnonzero(training):
            by_static.setdefault(self._static(self.models[k], gradient_steps), []).append(int(k))
        for static, chosen in by_static.items():
            mask = np.zeros(len(self.models), bool)
            mask[chosen] = True
            data = _stack_numpy([batch if mask[k] else template for k, batch in enumerate(batches)])
            if static not in self._updates:
                self._updates[static] = self._update_fn(static)
            self.states, losses = self._updates[static](self.states, data, mask)
            self._log(chosen, [np.asarray(loss) for loss in losses], gradient_steps)
        self.synced = [synced and not training[k] for k, synced in enumerate(self.synced)]

    def sync(self, k: int) -> None:
        """Write seed ``k``'s train states (and SAC's exploration key) from the stack into its model."""
        import jax

        if self.synced[k]:
            return
        model = self.models[k]
        leaves = [leaf[k] for leaf in jax.tree.leaves(self.states)]
        for (owner, name), value in zip(self.names, jax.tree.unflatten(self.treedefs[k], leaves)):
            setattr(model.policy if owner == "policy" else model, name, value)
        if self.sac:
            model.policy.key = self.explore_keys[k]
        self.synced[k] = True

    def _static(self, model: OffPolicyAlgorithm, gradient_steps: int) -> tuple:
        """What ``_train`` takes as compile-time constants and scalars, as SBX's ``train`` passes them."""
        offset = (updates_done(model) + 1) % model.policy_delay
        if self.sac:
            return gradient_steps, model.policy_delay, offset, model.tau, float(model.target_entropy)
        return (gradient_steps, model.policy_delay, offset, model.tau, model.target_policy_noise,
                model.target_noise_clip)

    def _update_fn(self, static: tuple) -> Callable:
        import jax
        import jax.numpy as jnp

        train = train_step(type(self.models[0]))
        if self.sac:
            gradient_steps, delay, offset, tau, entropy = static

            def one(data: Any, states: tuple) -> Any:
                return train(tau, entropy, gradient_steps, data, delay, offset, *states)
        else:
            gradient_steps, delay, offset, tau, noise, clip = static

            def one(data: Any, states: tuple) -> Any:
                return train(tau, gradient_steps, data, delay, offset, noise, clip, *states)

        @jax.jit
        def update(states: tuple, data: Any, mask: jax.Array) -> tuple:
            *new, losses = jax.vmap(one)(data, states)
            keep = lambda n, o: jnp.where(mask.reshape((-1,) + (1,) * (n.ndim - 1)), n, o)  # noqa: E731
            return jax.tree.map(keep, tuple(new), states), losses

        return update

    def _schedule_learning_rates(self, training: np.ndarray) -> None:
        """SAC's ``_update_learning_rate`` of the actor and critic, on the stacked optimiser states."""
        actor_rates, critic_rates = [], []
        for k, model in enumerate(self.models):
            actor = model.lr_schedule(progress_remaining(model))
            critic = model.initial_qf_learning_rate or actor
            actor_rates.append(actor)
            critic_rates.append(critic)
            if training[k]:
                model.logger.record("train/learning_rate_actor", actor)
                model.logger.record("train/learning_rate_critic", critic)
        qf_state, actor_state = self.states[0], self.states[1]
        actor_state.opt_state.hyperparams["learning_rate"] = np.asarray(actor_rates, np.float32)
        qf_state.opt_state.hyperparams["learning_rate"] = np.asarray(critic_rates, np.float32)

    def _log(self, chosen: list[int], losses: list[np.ndarray], gradient_steps: int) -> None:
        names = ("actor_loss", "critic_loss") + (("ent_coef_loss", "ent_coef") if self.sac else ())
        for k in chosen:
            model = self.models[k]
            model.logger.record("train/n_updates", count_updates(model, gradient_steps), exclude="tensorboard")
            for name, values in zip(names, losses):
                model.logger.record(f"train/{name}", float(values[k]))


def _stack(trees: list[Any]) -> Any:
    """Pytrees of the same shape (static fields may differ) stacked leaf by leaf, with the first's structure."""
    import jax
    import jax.numpy as jnp

    leaves = [jax.tree.leaves(tree) for tree in trees]
    return jax.tree.unflatten(jax.tree.structure(trees[0]), [jnp.stack(column) for column in zip(*leaves)])


def _stack_numpy(batches: list[Any]) -> Any:
    """Replay batches (NamedTuples of arrays) stacked field by field."""
    return type(batches[0])(*(np.stack(column) for column in zip(*batches)))


def _act_fn(apply: Callable, sac: bool) -> Callable:
    """The batched ``predict`` of SBX's TD3 (the deterministic actor) or SAC (a sample, with the key
    split of ``SACPolicy.reset_noise``)."""
    import jax
    import jax.numpy as jnp

    def one(params: Any, observation: jax.Array, key: jax.Array | None) -> tuple:
        if not sac:
            return apply(params, observation), key
        key, noise_key = jax.random.split(key, 2)
        return apply(params, observation).sample(seed=noise_key), key

    def act(params: Any, observations: jax.Array, keys: jax.Array | None, acting: jax.Array) -> tuple:
        actions, new_keys = jax.vmap(one)(params, observations, keys)
        if keys is not None:
            new_keys = jnp.where(acting[:, None], new_keys, keys)
        return actions, new_keys

    return act


def check_lockstep(model: OffPolicyAlgorithm) -> None:
    """ConfigError for what a lockstep group does not do: episode-based ``train_freq``, gSDE, parameter resets,
    dict observations."""
    if model.train_freq.unit != TrainFrequencyUnit.STEP:
        raise ConfigError(f"a group trains after a number of steps, not episodes: train_freq {model.train_freq} "
                          "cannot be grouped; give it in steps")
    if model.use_sde or getattr(model, "param_resets", None) or not isinstance(last_observation(model), np.ndarray):
        raise ConfigError("a group does not train gSDE, param_resets or dict observations; train those seeds alone")


@dataclass
class Member:
    """One seed of a lockstep group: its model, its callback (already set up by ``_setup_learn``), its
    total env steps and its NumPy random state."""

    model: OffPolicyAlgorithm
    callback: CallbackList
    total_timesteps: int
    random_state: list
    collected: int = 0  # env steps of its current rollout (train_freq)
    running: bool = True


class SyncFromGroup(BaseCallback):
    """First in a seed's callbacks: writes its train states from the group into its model on the steps
    where a later callback reads them (an evaluation, a periodic checkpoint)."""

    def __init__(self, group: Group, k: int, callbacks: list[BaseCallback]) -> None:
        super().__init__()
        self.group, self.k = group, k
        self.evaluations = [c for c in callbacks if isinstance(c, EvalCallback) and c.eval_freq > 0]
        self.checkpoints = [c for c in callbacks if hasattr(c, "due")]

    def _on_step(self) -> bool:
        # an EvalCallback counts this call after this callback: it evaluates when its next count is a multiple
        if (any((c.n_calls + 1) % c.eval_freq == 0 for c in self.evaluations)
                or any(c.due() for c in self.checkpoints)):
            self.group.sync(self.k)
        return True


class LockstepSignal:
    """SIGINT or SIGTERM held until every seed of a group has taken the same env steps, then handed to each
    seed's :class:`~sb3_vic.training.StopOnSignal`: the seeds stop, and checkpoint, at the same step (a signal
    that came between two seeds' steps stopped one a step before the other)."""

    def __init__(self, stops: list[Any]) -> None:
        self.stops, self.signum = stops, None

    def handle(self, signum: int, frame: Any) -> None:
        self.signum = signum

    def release(self) -> None:
        if self.signum is not None:
            for stop in self.stops:
                stop.handle(self.signum, None)


def learn_in_lockstep(members: list[Member], between_steps: Callable[[], None] = lambda: None) -> None:
    """SB3's ``OffPolicyAlgorithm.learn`` loop for every member at once, one env step of all at a time.

    Each member runs ``collect_rollouts`` one step at a time (its ``predict`` answers the first call
    with the group's batched action), trains when its rollout of ``train_freq`` steps is complete and
    it has passed ``learning_starts``, and stops when its callback says so or it reaches its total.
    ``between_steps`` runs before each step of all members (:meth:`LockstepSignal.release`)."""
    for member in members:
        check_lockstep(member.model)
    group = Group([member.model for member in members])
    for k, member in enumerate(members):
        sync = SyncFromGroup(group, k, member.callback.callbacks)
        sync.init_callback(member.model)
        member.callback.callbacks.insert(0, sync)
        member.callback.on_training_start({}, {})
        member.running = member.model.num_timesteps < member.total_timesteps
    one_step = TrainFreq(1, TrainFrequencyUnit.STEP)
    try:
        while any(member.running for member in members):
            between_steps()
            acting = np.array([m.running and m.model.num_timesteps >= m.model.learning_starts for m in members])
            actions = group.actions(acting) if acting.any() else None
            batches: list[Any] = [None] * len(members)
            steps = np.zeros(len(members), int)
            for k, member in enumerate(members):
                if not member.running:
                    continue
                model = member.model
                with numpy_random(member.random_state), answering_predict(model, actions[k] if acting[k] else None):
                    rollout = model.collect_rollouts(model.env, train_freq=one_step, action_noise=model.action_noise,
                                                     callback=member.callback, learning_starts=model.learning_starts,
                                                     replay_buffer=model.replay_buffer, log_interval=4)
                    member.collected += 1
                    if not rollout.continue_training:
                        member.running = False
                        continue
                    if member.collected < model.train_freq.frequency:
                        continue
                    gradient_steps = (model.gradient_steps if model.gradient_steps >= 0
                                      else member.collected * model.env.num_envs)
                    member.collected = 0
                    member.running = model.num_timesteps < member.total_timesteps
                    if model.num_timesteps > model.learning_starts and gradient_steps > 0:
                        batches[k] = sample_batch(model, gradient_steps)
                        steps[k] = gradient_steps
            for gradient_steps in sorted(set(steps[steps > 0])):
                group.update(steps == gradient_steps, batches, int(gradient_steps))
    finally:
        for k in range(len(members)):
            group.sync(k)
    for member in members:
        member.callback.on_training_end()


def sample_batch(model: OffPolicyAlgorithm, gradient_steps: int) -> Any:
    """``model``'s replay batch for ``train(gradient_steps)``, as SBX's ``train`` samples and converts it."""
    from sbx.common.type_aliases import ReplayBufferSamplesNp

    data = model.replay_buffer.sample(model.batch_size * gradient_steps, env=replay_normalizer(model))
    discounts = (np.full((model.batch_size * gradient_steps,), model.gamma, dtype=np.float32)
                 if data.discounts is None else data.discounts.numpy().flatten())
    return ReplayBufferSamplesNp(data.observations.numpy(), data.actions.numpy(), data.next_observations.numpy(),
                                 data.dones.numpy().flatten(), data.rewards.numpy().flatten(), discounts)


def replay_bytes_estimate(config: dict[str, Any]) -> int:
    """The bytes one seed's replay buffer takes when full (SB3 allocates it up front), from ``config``'s
    ``buffer_size`` (SB3's default 1e6) and its env's spaces: observations twice (unless
    ``optimize_memory_usage``), actions, and float32 rewards, dones and timeouts."""
    import gymnasium as gym

    from sb3_vic import runs

    env = gym.make(config["env_id"], **runs.env_kwargs_of(config))
    try:
        observation = int(np.prod(env.observation_space.shape)) * env.observation_space.dtype.itemsize
        action = int(np.prod(env.action_space.shape)) * 4
    finally:
        env.close()
    hyperparams = config["hyperparams"]
    copies = 1 if hyperparams.get("optimize_memory_usage") else 2
    return int(hyperparams.get("buffer_size", 1_000_000)) * (copies * observation + action + 3 * 4)


def group_runs(config: dict[str, Any], seeds: list[int], run_dirs: list[Path]) -> list[tuple[dict[str, Any], Path]]:
    """Each seed's config, recording the group it trains in (``group: {seeds, runs}``, the runs as folder
    names beside each other), with its run folder."""
    group = {"seeds": list(seeds), "runs": [run_dir.name for run_dir in run_dirs]}
    return [({**config, "seed": seed, "group": group}, run_dir) for seed, run_dir in zip(seeds, run_dirs)]


def resumable_members(run_dir: Path) -> tuple[list[tuple[dict[str, Any], Path]], list[str]]:
    """The members of ``run_dir``'s group that ``--resume`` continues (unfinished, with a checkpoint), and a
    line for each it cannot (finished ones are left alone silently)."""
    from sb3_vic import runs

    group = runs.read_run_config(run_dir)["group"]
    members, notes = [], []
    for name in group["runs"]:
        member = run_dir.parent / name
        if (member / "final_model.zip").exists():
            continue
        if runs.latest_checkpoint(member) is None:
            config = runs.read_run_config(member) if (member / runs.CONFIG).exists() else None
            seed = f"seed {config['seed']}" if config else name
            notes.append(f"{seed} ({member}) has no checkpoint yet and is not resumed; train it again with "
                         f"--seed {config['seed'] if config else 'SEED'}")
            continue
        members.append((runs.read_run_config(member), member))
    return members, notes


def check_group_fits(config: dict[str, Any], n_seeds: int) -> None:
    """ConfigError unless ``config``'s learner groups and ``n_seeds`` of its replay buffers fit in memory."""
    import psutil

    check_groupable(config["algo"], config.get("backend", "sb3"))
    check_memory(replay_bytes_estimate(config), n_seeds, psutil.virtual_memory().available)


def train_group(members: list[tuple[dict[str, Any], Path]], options: Any, resume: bool = False) -> bool:
    """Train (or, with ``resume``, continue from their checkpoints) the seeds ``members`` give as
    ``(config, run folder)``, in one process and in lockstep (:func:`learn_in_lockstep`).

    Returns True when every seed ran to its budget; False when a signal stopped them, after each saved
    a checkpoint. ConfigError, before anything is written, for a learner that cannot group or a group
    whose replay buffers would not fit in memory."""
    from sb3_vic.training import open_run

    if not resume:
        check_group_fits(members[0][0], len(members))
    with ExitStack() as stack:
        opened, lockstep = [], []
        for config, run_dir in members:
            run = open_run(config, run_dir, options, resume, stack)
            total, callback = setup_learn(run.model, run.steps_left, run.callback, not run.resumed)
            opened.append(run)
            lockstep.append(Member(run.model, callback, total, [np.random.get_state()]))
        held = LockstepSignal([run.stop for run in opened])
        with stopping_on_signals([held]):
            learn_in_lockstep(lockstep, held.release)
        return all([run.finish() for run in opened])
