"""Learning itself: each learner family, on SB3 and on SBX, and each of the paper's parametrisations, learns to
press the lever of ``tests/lever.py`` on its scale with 5 N.

The threshold is physical. A return above ``-10`` over the 50-step episode means a mean force error under
1 N (the reward is ``-|F - F*| / F*`` per step, ``F*`` = 5 N), counting the approach. The lever resting on
the scale under its own weight presses with about 3 N (``resting_force``), 2 N short, and so scores about
-20; the untrained policies score -43 to -50 (their lever stands off the scale).
Each test is seeded: the same seed gives the same run, so a pass is not luck; the budgets are about 1.5x the
step at which each one first crossed the threshold here (TD3 1500-2000 steps, SAC 2500-3000, SBX 1000-2000).
They are in the slow tier: select them with ``pytest -m slow -k learns_to``.
"""

import gymnasium as gym
import numpy as np
import pytest
from lever import LeverEnv, resting_force
from stable_baselines3.common.evaluation import evaluate_policy

from sb3_vic.algos import algo_class
from sb3_vic.registration import register_robot, unregister_robot
from sb3_vic.training import TrainOptions, run_config, train

TARGET = 5.0  # N
TASK = {"target_force": TARGET, "start_range": (0.3, 0.45)}  # rad: starts 1-9 cm over the scale
EPISODE_STEPS = 50
#: a mean force error under 1 N over the episode
THRESHOLD = -EPISODE_STEPS * 1.0 / TARGET
ENTRY = ("  n_timesteps: {steps}\n  learning_starts: 300\n  batch_size: 64\n  learning_rate: 0.001\n  gamma: 0.9\n"
         "  policy_kwargs: 'dict(net_arch=[32, 32])'\n")
TD3_NOISE = "  noise_type: normal\n  noise_std: 0.3\n"


@pytest.fixture(scope="module")
def lever_ids():
    ids = register_robot("PressLever", LeverEnv, TASK)
    yield ids
    unregister_robot("PressLever")


def test_the_threshold_is_not_met_by_the_lever_resting_on_the_scale(lever_ids):
    assert TARGET - resting_force() > 1.5  # N short of the target
    env = gym.make("sb3_vic/PressLever-Torque-v0")
    returns = []
    for seed in range(5):
        env.reset(seed=seed)
        returns.append(sum(env.step(np.zeros(1))[1] for _ in range(EPISODE_STEPS)))
    assert max(returns) < THRESHOLD - 5


def learned_return(tmp_path, algo, backend, control, steps):
    """Mean return over 10 deterministic episodes of a policy trained by ``sb3_vic.training.train``."""
    conf = tmp_path / "press.yml"
    entry = ENTRY.format(steps=steps) + (TD3_NOISE if algo == "td3" else "")
    conf.write_text(f"sb3_vic/PressLever-{control}-v0:\n{entry}")
    config = run_config(algo, f"PressLever-{control}-v0", seed=0, conf_file=conf, backend=backend)
    assert train(config, tmp_path / "run", TrainOptions(eval_freq=-1, checkpoint_freq=-1, progress_bar=False))
    model = algo_class(algo, backend).load(tmp_path / "run" / "final_model.zip", device="cpu")
    env = gym.make(f"sb3_vic/PressLever-{control}-v0")
    env.reset(seed=100)
    mean, _ = evaluate_policy(model, env, n_eval_episodes=10, warn=False)
    untrained = algo_class(algo, backend)("MlpPolicy", env, seed=0, policy_kwargs={"net_arch": [32, 32]})
    before, _ = evaluate_policy(untrained, env, n_eval_episodes=10, warn=False)
    env.close()
    return before, mean


@pytest.mark.slow
@pytest.mark.parametrize("control", ["Torque", "FixedGain", "VariableGain"])
def test_td3_learns_to_press_the_scale_with_each_parametrisation(tmp_path, lever_ids, control):
    before, after = learned_return(tmp_path, "td3", "sb3", control, 3000)
    assert before < THRESHOLD < after


@pytest.mark.slow
def test_sac_learns_to_press_the_scale(tmp_path, lever_ids):
    before, after = learned_return(tmp_path, "sac", "sb3", "VariableGain", 4000)
    assert before < THRESHOLD < after


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["td3", "sac"])
def test_sbx_learns_to_press_the_scale(tmp_path, lever_ids, algo):
    pytest.importorskip("sbx", reason="SBX is in the dev extras; CI installs it")
    before, after = learned_return(tmp_path, algo, "sbx", "VariableGain", 3000)
    assert before < THRESHOLD < after
