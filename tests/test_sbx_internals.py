"""Each private SB3 or SBX name that grouped seeds use (sb3_vic.sbx_internals), against the installed releases: a
release that renames or re-signs one fails here by name."""

import inspect

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.callbacks import BaseCallback

from sb3_vic import sbx_internals as internals

sbx = pytest.importorskip("sbx")
ENV = "sb3_vic/Hopper-VariableGain-v0"


@pytest.fixture(scope="module", params=["td3", "sac"])
def trained(request):
    """A tiny SBX model of each kind that has taken gradient steps."""
    algorithm = {"td3": sbx.TD3, "sac": sbx.SAC}[request.param]
    model = algorithm("MlpPolicy", gym.make(ENV, episode_duration=0.3), learning_starts=50, batch_size=16,
                      policy_kwargs={"net_arch": [8, 8]}, seed=0)
    model.learn(120)
    return model


def test_last_observation_is_what_the_next_step_acts_on(trained):
    observation = internals.last_observation(trained)
    assert isinstance(observation, np.ndarray) and observation.shape == (1, *trained.observation_space.shape)


def test_the_update_count_is_read_and_added_to(trained):
    before = internals.updates_done(trained)
    assert before > 0  # 120 steps after 50 without updates, one gradient step each
    assert internals.count_updates(trained, 3) == before + 3 == internals.updates_done(trained)
    internals.count_updates(trained, -3)


def test_progress_remaining_is_the_schedules_fraction(trained):
    assert 0.0 <= internals.progress_remaining(trained) <= 1.0


def test_the_replay_normalizer_is_none_without_normalize(trained):
    assert internals.replay_normalizer(trained) is None


def test_setup_learn_returns_the_budget_and_a_set_up_callback(trained):
    total, callback = internals.setup_learn(trained, 10, None, reset_num_timesteps=False)
    assert total == trained.num_timesteps + 10 and isinstance(callback, BaseCallback)


@pytest.mark.parametrize("name, parameters", [("TD3", internals.TD3_TRAIN_PARAMETERS),
                                              ("DDPG", internals.TD3_TRAIN_PARAMETERS),
                                              ("SAC", internals.SAC_TRAIN_PARAMETERS)])
def test_sbxs_train_step_takes_the_parameters_groups_pass(name, parameters):
    step = internals.train_step(getattr(sbx, name))
    assert tuple(inspect.signature(step).parameters) == parameters


def test_predict_answers_the_groups_action_once_then_as_usual(trained):
    action = np.full((1, *trained.action_space.shape), 0.25, dtype=np.float32)
    observation = internals.last_observation(trained)
    with internals.answering_predict(trained, action):
        assert trained.predict(observation)[0] is action  # the exploring call for the last observation
        assert trained.predict(observation)[0] is not action  # once only
    assert "predict" not in vars(trained)  # the class's predict again
