"""Bad input, configs that try to run code, divergence, interruption and determinism."""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import torch
from conftest import default_sigint, rollout
from stable_baselines3 import TD3
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_vic.config import ConfigError, entry_for, load_config, parse_value
from sb3_vic.envs import HopperEnv, KukaCircleEnv
from sb3_vic.runs import checkpoints, latest_checkpoint
from sb3_vic.train import main

FAST = ["--eval-freq", "-1", "--no-progress", "--hyperparams", "learning_starts:100", "batch_size:32",
        "--env-kwargs", "episode_duration:0.2"]


def cli(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "sb3_vic.train", *args], capture_output=True, text=True, **kwargs)


# --- bad input ---------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, match", [
    ({"kp": -1.0}, "kp must be finite and > 0"),
    ({"kp": 0.0}, "kp must be finite and > 0"),
    ({"decimation": 0}, "decimation must be an integer >= 1"),
    ({"decimation": "8"}, "'decimation' .* must be a number"),
    ({"randomize_ground": "yes"}, "must be True or False"),
    ({"stiffness": 3.0}, "unknown kwarg 'stiffness'"),
])
def test_bad_env_kwargs_raise_value_error(kwargs, match):
    with pytest.raises(ValueError, match=match):
        gym.make("sb3_vic/Hopper-FixedGain-v0", **kwargs)


ZERO = [0.0, 0.0]


@pytest.mark.parametrize("command, match", [
    ([0.0, 0.0], "must be a dict with keys"),
    ({"q_des": ZERO, "kp": ZERO, "kd": ZERO}, "must be a dict with keys"),
    ({"q_des": ZERO, "kp": ZERO, "kd": ZERO, "tau_ff": ZERO, "extra": ZERO}, "must be a dict with keys"),
    ({"q_des": [0.0], "kp": ZERO, "kd": ZERO, "tau_ff": ZERO}, r"must be 2 numbers .*'q_des': \(1,\)"),
    ({"q_des": ["a", "b"], "kp": ZERO, "kd": ZERO, "tau_ff": ZERO}, "must be 2 numbers"),
    ({"q_des": [[1.0], [2.0, 3.0]], "kp": ZERO, "kd": ZERO, "tau_ff": ZERO}, "'q_des': 'ragged'"),
    ({"q_des": [np.nan, 0.0], "kp": ZERO, "kd": ZERO, "tau_ff": ZERO}, "must be finite, got {'q_des'"),
    ({"q_des": ZERO, "kp": [-1.0, 0.0], "kd": ZERO, "tau_ff": ZERO}, "gains must be >= 0"),
])
def test_bad_commands_raise_value_error(command, match):
    env = gym.make("sb3_vic/Hopper-Torque-v0").unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        env.step(command)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the display check is for Linux")
def test_gui_without_a_display_is_a_value_error_not_an_exit():
    """pybullet's GUI on a headless Linux machine printed "cannot connect to X server" and ended the process.
    sb3_vic reads the display at import, so the check runs in a process started without one."""
    code = ("import gymnasium as gym\n"
            "try:\n    gym.make('sb3_vic:sb3_vic/Hopper-Torque-v0', render_mode='human')\n"
            "except ValueError as error:\n    print(error)\n")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode == 0, result.stderr
    assert re.search("needs a display.*render_mode='rgb_array'", result.stdout), result.stdout


@pytest.mark.parametrize("env_class", [HopperEnv, KukaCircleEnv])
def test_step_before_reset_is_refused(env_class):
    """Without reset the world is as loaded (the hopper's leg inside the ground): no silent step."""
    env = env_class()
    zero = np.zeros(env.n_joints)
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        env.step({"q_des": zero, "kp": zero, "kd": zero, "tau_ff": zero})
    env.reset(seed=0)
    env.step({"q_des": zero, "kp": zero, "kd": zero, "tau_ff": zero})


@pytest.mark.parametrize("kp_range", [(10.0, 0.5), (0.0, 10.0), (-1.0, 10.0), (5.0, 5.0)])
def test_bad_gain_ranges_raise_value_error(kp_range):
    with pytest.raises(ValueError, match="kp_range"):
        gym.make("sb3_vic/Hopper-VariableGain-v0", kp_range=kp_range)


def test_cli_refuses_a_negative_gain_in_one_line():
    result = cli("--algo", "td3", "--env", "sb3_vic/Hopper-FixedGain-v0", "--env-kwargs", "kp:-1")
    assert result.returncode != 0 and "Traceback" not in result.stderr
    assert result.stderr.strip().splitlines()[-1] == "sb3_vic.train: error: kp must be finite and > 0, got -1"


def test_malformed_yaml_names_file_and_line(tmp_path):
    path = tmp_path / "bad.yml"
    path.write_text("sb3_vic/Hopper-Torque-v0:\n  n_timesteps: 100\n  gamma: [0.9\n")
    with pytest.raises(ConfigError, match=rf"malformed YAML in {path}, line \d"):
        load_config(path)
    result = cli("--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--conf-file", str(path))
    assert "Traceback" not in result.stderr and f"malformed YAML in {path}, line" in result.stderr


def test_entry_without_n_timesteps_is_refused(tmp_path):
    path = tmp_path / "c.yml"
    path.write_text("sb3_vic/Hopper-Torque-v0:\n  gamma: 0.9\n")
    with pytest.raises(ConfigError, match="lacks n_timesteps"):
        entry_for(load_config(path), "sb3_vic/Hopper-Torque-v0", path)


# --- configs never execute code ------------------------------------------------------------
def test_zoo_forms_are_accepted():
    assert parse_value("dict(net_arch=[400, 300])") == {"net_arch": [400, 300]}
    assert parse_value("dict(net_arch=dict(pi=[64], qf=[64, 64]), activation_fn=nn.Tanh)") == {
        "net_arch": {"pi": [64], "qf": [64, 64]}, "activation_fn": torch.nn.Tanh}
    assert parse_value("{'gamma': -0.5, 'n': (1, 'episode')}") == {"gamma": -0.5, "n": (1, "episode")}


@pytest.mark.parametrize("text", [
    "__import__('os').system('touch {marker}')",
    "dict(a=open('{marker}', 'w'))",
    "[x for x in ().__class__.__bases__[0].__subclasses__()]",
    "nn.ReLU.__init__.__globals__",
    "exec('open(\"{marker}\", \"w\")')",
    "lambda: 0",
])
def test_malicious_strings_are_refused_and_nothing_runs(tmp_path, text):
    marker = tmp_path / "pwned"
    with pytest.raises(ConfigError, match="not allowed|cannot parse"):
        parse_value(text.format(marker=marker))
    assert not marker.exists()


def test_malicious_configs_run_nothing_through_the_cli(tmp_path):
    marker = tmp_path / "pwned"
    python_tag = tmp_path / "tag.yml"
    python_tag.write_text(f"sb3_vic/Hopper-Torque-v0:\n  n_timesteps: !!python/object/apply:os.system "
                          f"['touch {marker}']\n")
    kwargs_string = tmp_path / "string.yml"
    kwargs_string.write_text(f"sb3_vic/Hopper-Torque-v0:\n  n_timesteps: 100\n"
                             f"  policy_kwargs: \"__import__('os').system('touch {marker}')\"\n")
    for path in (python_tag, kwargs_string):
        result = cli("--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--conf-file", str(path),
                     "-f", str(tmp_path / "logs"), "--no-progress")
        assert result.returncode != 0 and "Traceback" not in result.stderr, result.stderr
        assert not marker.exists()
    hyper = cli("--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--hyperparams",
                f"policy_kwargs:__import__('os').system('touch {marker}')", "-f", str(tmp_path / "logs"))
    assert hyper.returncode != 0 and "not allowed" in hyper.stderr and not marker.exists()


# --- divergence ------------------------------------------------------------------------------
def test_divergence_truncates_with_a_flag_and_training_goes_on(tmp_path):
    env = gym.make("sb3_vic/Hopper-Torque-v0", divergence_velocity=2.0)
    _, rewards, infos = rollout(env, np.ones((100, 2)))
    assert infos[-1]["diverged"] and len(rewards) < 100
    assert not any(info["diverged"] for info in infos[:-1])
    main(["--algo", "td3", "--backend", "sb3",
          "--env", "sb3_vic/Hopper-Torque-v0", "-n", "300", "-f", str(tmp_path), *FAST,
          "divergence_velocity:2.0"])
    run = tmp_path / "td3" / "Hopper-Torque-v0_1"
    events = EventAccumulator(str(next(run.glob("events.out.tfevents.*"))))
    events.Reload()
    assert max(e.value for e in events.Scalars("rollout/diverged_fraction")) > 0


# --- interruption ------------------------------------------------------------------------------
def wait_until(condition, proc: subprocess.Popen) -> None:
    """Return once ``condition()`` holds (a file the run writes); fail with the run's stderr if it exits first.
    No deadline: on a loaded machine the run is slower, not wrong (pytest's own timeout, if any, ends a hang)."""
    while not condition():
        if proc.poll() is not None:
            pytest.fail(f"the run exited ({proc.returncode}) before the awaited file appeared: {proc.stderr.read()}")
        time.sleep(0.05)


@pytest.mark.parametrize("signum, normalize", [(signal.SIGINT, False), (signal.SIGTERM, True)])
def test_signal_saves_a_checkpoint_and_resume_continues(tmp_path, signum, normalize):
    proc = subprocess.Popen([sys.executable, "-m", "sb3_vic.train", "--algo", "td3", "--backend", "sb3", "--env",
                             "sb3_vic/Hopper-VariableGain-v0", "-n", "2000", "-f", str(tmp_path), *FAST[:3],
                             "--hyperparams", "learning_starts:100", "batch_size:32", f"normalize:{normalize}",
                             *FAST[-2:]],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=default_sigint)
    run = tmp_path / "td3" / "Hopper-VariableGain-v0_1"
    csv = run / "progress.csv"  # training has logged a few hundred steps
    wait_until(lambda: csv.exists() and len(csv.read_text().splitlines()) > 8, proc)
    proc.send_signal(signum)
    _, err = proc.communicate()
    assert proc.returncode != 0 and "Traceback" not in err
    assert f"continue with: python -m sb3_vic.train --resume {run}" in err
    checkpoint = latest_checkpoint(run)
    assert [p.name for p in (run / "checkpoint").iterdir()] == [checkpoint.name]  # the one at the signal
    expected = ["model.zip", "replay_buffer.pkl"] + (["vecnormalize.pkl"] if normalize else [])
    assert sorted(p.name for p in checkpoint.iterdir()) == expected  # and no temporaries
    saved = TD3.load(checkpoint / "model.zip")
    steps = saved.num_timesteps
    assert 100 < steps < 2000
    saved.load_replay_buffer(checkpoint / "replay_buffer.pkl")
    # SB3 counts the env step during which learn() was stopped but does not store its transition
    assert saved.replay_buffer.size() == steps - 1
    first_csv = (run / "progress.csv").read_text()

    main(["--resume", str(run), "--no-progress", "--eval-freq", "-1"])
    final = TD3.load(run / "final_model.zip")
    assert (run / "vecnormalize.pkl").exists() == normalize
    assert final.num_timesteps == 2000
    assert (run / "progress.csv").read_text() == first_csv  # the first segment is kept
    resumed_steps = [int(float(line.split(",")[header_index(run / "progress_2.csv", "time/total_timesteps")]))
                     for line in (run / "progress_2.csv").read_text().splitlines()[1:]]
    assert min(resumed_steps) > steps  # the curves continue where they stopped
    tb_steps = []
    for events_file in sorted(run.glob("events.out.tfevents.*")):
        events = EventAccumulator(str(events_file))
        events.Reload()
        tb_steps.append([e.step for e in events.Scalars("rollout/ep_rew_mean")])
    assert len(tb_steps) == 2 and max(tb_steps[0]) <= steps < min(tb_steps[1])


@pytest.mark.slow
def test_a_killed_run_resumes_from_its_latest_periodic_checkpoint(tmp_path):
    """SIGKILL (as an OOM kill or a power cut) gives no chance to save: only the periodic checkpoint survives."""
    proc = subprocess.Popen([sys.executable, "-m", "sb3_vic.train", "--algo", "td3", "--backend", "sb3", "--env",
                             "sb3_vic/Hopper-VariableGain-v0", "-n", "1500", "-f", str(tmp_path), "--no-progress",
                             "--checkpoint-freq", "500", "--eval-freq", "250", "--eval-episodes", "1",
                             "--hyperparams", "learning_starts:100", "batch_size:32",
                             "--env-kwargs", "episode_duration:0.2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    run = tmp_path / "td3" / "Hopper-VariableGain-v0_1"
    wait_until(lambda: checkpoints(run), proc)
    proc.kill()
    proc.communicate()
    assert proc.returncode == -signal.SIGKILL and not (run / "final_model.zip").exists()
    (steps, folder), = checkpoints(run)
    assert steps in (500, 1000)  # the periodic ones before the end (however far the run got before the kill)
    saved = TD3.load(folder / "model.zip")
    assert saved.num_timesteps == steps

    main(["--resume", str(run), "--no-progress", "--eval-freq", "250", "--eval-episodes", "1",
          "--checkpoint-freq", "500"])
    final = TD3.load(run / "final_model.zip")
    assert final.num_timesteps == 1500
    evaluations = np.load(run / "evaluations.npz")["timesteps"].tolist()
    assert evaluations == [250, 500, 750, 1000, 1250, 1500]  # none lost, none twice
    assert [s for s, _ in checkpoints(run)] == [1500]  # the last periodic one; the older ones were dropped


def header_index(csv: Path, column: str) -> int:
    return csv.read_text().splitlines()[0].split(",").index(column)


def test_resume_of_a_finished_run_is_refused(tmp_path):
    main(["--algo", "td3", "--backend", "sb3",
          "--env", "sb3_vic/Hopper-Torque-v0", "-n", "200", "-f", str(tmp_path), *FAST])
    result = cli("--resume", str(tmp_path / "td3" / "Hopper-Torque-v0_1"))
    assert result.returncode != 0 and "has no checkpoint to resume from (it finished)" in result.stderr


# --- determinism ---------------------------------------------------------------------------------
def test_same_seed_gives_identical_first_updates(tmp_path):
    params = []
    for folder in ("a", "b"):
        main(["--algo", "td3", "--backend", "sb3",
              "--env", "sb3_vic/Hopper-VariableGain-Tracking-v0", "-n", "300", "--seed", "5",
              "-f", str(tmp_path / folder), *FAST])
        model = TD3.load(tmp_path / folder / "td3" / "Hopper-VariableGain-Tracking-v0_1" / "final_model.zip")
        params.append([p.detach().clone() for p in model.policy.parameters()])
    assert all(torch.equal(a, b) for a, b in zip(*params))
    initial = TD3("MlpPolicy", gym.make("sb3_vic/Hopper-VariableGain-Tracking-v0"), seed=5,
                  policy_kwargs={"net_arch": [64, 64]})
    assert not all(torch.equal(a, b) for a, b in zip(params[0], initial.policy.parameters()))  # it did train


def test_a_malformed_run_config_is_reported_as_malformed_with_its_file_and_line(tmp_path):
    main(["--algo", "td3", "--backend", "sb3",
          "--env", "sb3_vic/Hopper-Torque-v0", "-n", "200", "-f", str(tmp_path), *FAST])
    run = tmp_path / "td3" / "Hopper-Torque-v0_1"
    (run / "config.yml").write_text("algo: td3\nenv_id: [unclosed\n")
    for result in (cli("--resume", str(run)),
                   subprocess.run([sys.executable, "-m", "sb3_vic.evaluate", "--model", str(run / "final_model.zip")],
                                  capture_output=True, text=True)):
        assert result.returncode != 0 and "Traceback" not in result.stderr
        assert f"malformed YAML in {run / 'config.yml'}, line 3: " in result.stderr, result.stderr
