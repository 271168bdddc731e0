import os
import signal
import tempfile

# Ray on the loopback only, in every test: without it Ray addresses its own nodes by this machine's
# network IP (ray._private.services.get_node_ip_address), and a cluster bound to 127.0.0.1 is unreachable.
os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
# JAX's persistent compilation cache, shared by the suite's processes (its workers and the CLIs its tests start):
# each SBX process otherwise compiles the same update and actor again, about 15 s of a 50 s grouped CLI test here.
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", os.path.join(tempfile.gettempdir(), "sb3_vic-tests-jax-cache"))
os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS", "0")
os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_ENTRY_SIZE_BYTES", "0")

import numpy as np
import pytest
import torch

from sb3_vic.envs import HopperEnv

# One torch thread, as sb3_vic.train uses: on 2 cores with other work beside it, torch's default of one
# thread per core made a 1500-step TD3 run take 65 s instead of 12.
torch.set_num_threads(1)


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


def default_sigint() -> None:
    """``preexec_fn`` of a child process a test sends SIGINT: a background job of a shell starts with SIGINT
    ignored and its children inherit that (Python then installs no KeyboardInterrupt handler), so the
    signal would do nothing when the suite itself runs in the background."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
