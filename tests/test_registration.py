"""Registered ids, the checkers of gymnasium and SB3, determinism, and physics servers freed."""

import copy
import gc
import importlib.util
import pickle
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pybullet as p
import pytest
from conftest import rollout
from gymnasium.utils.env_checker import check_env as gymnasium_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import sb3_vic
from sb3_vic.envs import HopperEnv
from sb3_vic.wrappers import FixedGainPD, TorqueControl, TrajectoryTrackingReward, VariableGainPD

HOPPER_IDS = {
    "sb3_vic/Hopper-Torque-v0": (TorqueControl, False, 2),
    "sb3_vic/Hopper-FixedGain-v0": (FixedGainPD, False, 2),
    "sb3_vic/Hopper-FixedGain-Tracking-v0": (FixedGainPD, True, 2),
    "sb3_vic/Hopper-VariableGain-v0": (VariableGainPD, False, 4),
    "sb3_vic/Hopper-VariableGain-Tracking-v0": (VariableGainPD, True, 4),
}


def test_registered_ids():
    assert set(HOPPER_IDS) <= set(sb3_vic.registered_ids())
    for env_id in sb3_vic.registered_ids():
        assert env_id in gym.registry


@pytest.mark.parametrize("env_id", sorted(HOPPER_IDS))
def test_each_id_builds_its_wrappers_and_passes_the_checkers(env_id):
    control, tracking, action_dim = HOPPER_IDS[env_id]
    env = gym.make(env_id)
    assert env.action_space == gym.spaces.Box(-1.0, 1.0, (action_dim,), np.float32)
    assert env.observation_space.shape == (6,)
    outer = env.env.env  # inside gym.make's OrderEnforcing and PassiveEnvChecker
    assert isinstance(outer, TrajectoryTrackingReward if tracking else control)
    parametrisation = outer.env if tracking else outer
    assert type(parametrisation) is control and isinstance(parametrisation.env, HopperEnv)
    sb3_check_env(env, warn=True)
    gymnasium_check_env(gym.make(env_id).env.env, skip_render_check=True)


def test_fixed_gain_kp_kwarg():
    assert gym.make("sb3_vic/Hopper-FixedGain-v0").spec.kwargs["kp"] == 5.0
    env = gym.make("sb3_vic/Hopper-FixedGain-v0", kp=3.0)
    env.reset(seed=0)
    np.testing.assert_allclose(env.step(np.zeros(2))[4]["kp"], [3.0, 3.0])


def test_unknown_kwarg_names_the_allowed_ones():
    with pytest.raises(ValueError, match="unknown kwarg 'kpp'.*'kp'"):
        gym.make("sb3_vic/Hopper-FixedGain-v0", kpp=3.0)


def test_make_with_module_prefix_needs_no_prior_import():
    code = ("import gymnasium as gym; env = gym.make('sb3_vic:sb3_vic/Hopper-VariableGain-v0'); "
            "print(env.action_space.shape)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().endswith("(4,)")


def test_subproc_vec_env_workers_make_the_prefixed_ids():
    """SB3's SubprocVecEnv workers start from a forkserver without the caller's imports (README)."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    envs = make_vec_env("sb3_vic:sb3_vic/Hopper-Torque-v0", n_envs=2, seed=0, vec_env_cls=SubprocVecEnv)
    try:
        assert envs.reset().shape == (2, 6)
        obs, rewards, dones, infos = envs.step(np.zeros((2, 2)))
        assert obs.shape == (2, 6) and {"q_des", "reward_terms"} <= set(infos[0])
    finally:
        envs.close()


def test_an_env_dropped_without_close_frees_its_physics_server():
    """Each PyBullet server holds about 30 MB: a loop of ``gym.make(id).action_space`` used to run out of memory."""
    env = gym.make("sb3_vic/KukaCircle-Torque-v0")
    env.reset(seed=0)
    client = env.unwrapped._client
    assert p.isConnected(client)
    del env
    gc.collect()
    assert not p.isConnected(client)



def test_closing_twice_and_exiting_without_close_print_nothing():
    """close() then garbage collection, and a script that ends without close() (at interpreter exit
    pybullet's module may be torn down before the env): no traceback on stderr."""
    # with JAX imported (SBX's users) the interpreter tears pybullet's module down before the env: the case that
    # printed "Exception ignored in ImpedanceEnv.__del__ ... TypeError"
    jax = "import jax\n" if importlib.util.find_spec("jax") else ""
    code = (jax + "import gc, gymnasium as gym\n"
            "closed = gym.make('sb3_vic:sb3_vic/Hopper-Torque-v0'); closed.close(); del closed; gc.collect()\n"
            "kept = gym.make('sb3_vic/KukaCircle-Torque-v0'); kept.reset(seed=0)\n"
            "print('done')\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0 and result.stdout.strip().endswith("done")
    assert "Traceback" not in result.stderr and "Exception ignored" not in result.stderr, result.stderr


@pytest.mark.parametrize("copy_of", [lambda env: copy.copy(env.unwrapped), copy.deepcopy, pickle.dumps])
def test_an_env_cannot_be_copied_so_no_copy_closes_its_server(copy_of):
    """(A shallow copy of a wrapper shares the env itself, which is fine.)"""
    env = gym.make("sb3_vic/Hopper-Torque-v0")
    env.reset(seed=0)
    with pytest.raises(TypeError, match="owns a PyBullet server and cannot be copied or pickled"):
        copy_of(env)
    gc.collect()
    assert p.isConnected(env.unwrapped._client)
    env.step(env.action_space.sample())


@pytest.mark.parametrize("env_id", sb3_vic.registered_ids())
def test_seeded_runs_are_deterministic(env_id):
    """Every id: the same seed and actions give identical observations, rewards and randomisation."""
    env = gym.make(env_id)
    actions = np.random.default_rng(1).uniform(-1, 1, (150, env.action_space.shape[0]))
    obs_a, rewards_a, infos_a = rollout(env, actions, seed=7)
    obs_b, rewards_b, infos_b = rollout(gym.make(env_id), actions, seed=7)
    np.testing.assert_array_equal(obs_a, obs_b)
    np.testing.assert_array_equal(rewards_a, rewards_b)
    keys = ("ground_height",) if "Hopper" in env_id else ("table_height", "table_friction", "table_stiffness")
    for key in keys:
        assert [i[key] for i in infos_a] == [i[key] for i in infos_b]
    obs_c, _, _ = rollout(gym.make(env_id), actions, seed=8)
    assert not np.array_equal(obs_a[0], obs_c[0])


def test_every_spec_round_trips_through_json_and_makes_the_same_env():
    from gymnasium.envs.registration import EnvSpec

    for env_id in sb3_vic.registered_ids():
        spec = gym.make(env_id).spec
        assert spec.entry_point.startswith("sb3_vic.registration:make_")
        again = gym.make(EnvSpec.from_json(spec.to_json()))
        assert again.action_space == gym.make(env_id).action_space


def test_gymnasium_check_env_passes_on_every_unwrapped_env_headless(monkeypatch):
    """gymnasium's checker opens each listed render mode: "human" is listed only where a display exists."""
    from sb3_vic.envs.base import HAS_DISPLAY

    for env_id in sb3_vic.registered_ids():
        env = gym.make(env_id).unwrapped
        assert ("human" in env.metadata["render_modes"]) == HAS_DISPLAY
        gymnasium_check_env(env)
        env.close()
