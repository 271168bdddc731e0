import numpy as np
import pytest

from sb3_vic.envs import HopperEnv


@pytest.fixture
def hopper():
    env = HopperEnv(randomize_ground=False)
    env.reset(seed=0)
    yield env
    env.close()


def rollout(env, actions, seed=0):
    """Observations, rewards and infos of ``env`` under a fixed action sequence."""
    obs, _ = env.reset(seed=seed)
    observations, rewards, infos = [obs], [], []
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        rewards.append(reward)
        infos.append(info)
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards), infos
