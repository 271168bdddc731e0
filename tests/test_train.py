"""Smoke runs of ``python -m sb3_vic.train`` and of rl_zoo3 on our configs; one-line errors."""

import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import torch
import yaml
from stable_baselines3 import DDPG, TD3
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_vic.algos import sbx_installed
from sb3_vic.policies import MlpPolicy
from sb3_vic.registration import robot_class
from sb3_vic.runs import RunFolderTaken, evaluation_metrics
from sb3_vic.train import build_parser, main, resolve_config
from sb3_vic.training import TrainOptions, run_config, train, with_fast_implementations

ROOT = Path(__file__).resolve().parents[1]
SHORT = ["-n", "400", "--eval-freq", "200", "--eval-episodes", "1", "--no-progress",
         "--hyperparams", "learning_starts:100", "batch_size:32"]


@pytest.mark.parametrize("algo", ["td3", "ddpg"])
def test_short_training_writes_models_evaluations_config_and_tensorboard(tmp_path, algo):
    main(["--algo", algo, "--backend", "sb3",
          "--env", "sb3_vic/Hopper-VariableGain-v0", "-f", str(tmp_path), "--seed", "3", *SHORT,
          "--env-kwargs", "episode_duration:0.5"])
    run = tmp_path / algo / "Hopper-VariableGain-v0_1"
    for name in ("final_model.zip", "best_model.zip", "evaluations.npz", "config.yml", "progress.csv"):
        assert (run / name).is_file(), name
    config = yaml.safe_load((run / "config.yml").read_text())
    assert config["env_id"] == "sb3_vic/Hopper-VariableGain-v0" and config["seed"] == 3
    assert config["hyperparams"]["n_timesteps"] == 400 and config["env_kwargs"] == {"episode_duration": 0.5}
    assert np.load(run / "evaluations.npz")["timesteps"].tolist() == [200, 400]
    events = EventAccumulator(str(next(run.glob("events.out.tfevents.*"))))
    events.Reload()
    tags = set(events.Tags()["scalars"])
    assert {"rollout/ep_rew_mean", "reward_terms/height", "reward_terms/impact", "impedance/kp_mean_0",
            "impedance/target_error_1", "eval/mean_reward", "eval_metrics/hops", "eval_metrics/peak_force_bw",
            "eval_metrics/solved", "eval_metrics/gain_chatter"} <= tags
    kp_values = [e.value for e in events.Scalars("impedance/kp_mean_0")]
    assert all(0.5 <= v <= 10.0 for v in kp_values)
    evaluations = evaluation_metrics(run)  # each evaluation's step with the metrics logged for it
    assert [step for step, _ in evaluations] == [200, 400]
    assert [metrics["hops"] for _, metrics in evaluations] == [e.value for e in events.Scalars("eval_metrics/hops")]


def test_runs_are_never_overwritten_and_models_load(tmp_path):
    for _ in range(2):
        main(["--algo", "td3", "--backend", "sb3", "--env", "Hopper-FixedGain-Tracking-v0", "-f", str(tmp_path), *SHORT,
              "--eval-freq", "-1", "--env-kwargs", "kp:3.0"])
    runs = sorted(p.name for p in (tmp_path / "td3").iterdir())
    assert runs == ["Hopper-FixedGain-Tracking-v0_1", "Hopper-FixedGain-Tracking-v0_2"]
    model = TD3.load(tmp_path / "td3" / runs[0] / "final_model.zip")
    assert model.action_space.shape == (2,)
    assert isinstance(model.policy, MlpPolicy)
    assert model.actor.optimizer.defaults["foreach"] and model.critic.optimizer.defaults["foreach"]


def test_runs_started_at_once_get_a_folder_each(tmp_path):
    """Two CLI runs started together both pick ``_1`` and build their models; the first to write
    its config.yml keeps the folder and the other moves on to ``_2`` (it used to write into ``_1`` too)."""
    command = [sys.executable, "-m", "sb3_vic.train", "--algo", "td3", "--backend", "sb3", "--env", "Hopper-Torque-v0",
               "-f", str(tmp_path), *SHORT, "--eval-freq", "-1"]
    runs = [subprocess.Popen([*command, "--seed", str(seed)], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True) for seed in (1, 2)]
    outcomes = [run.communicate() for run in runs]  # waits for both to exit, however loaded the machine
    assert all(run.returncode == 0 for run in runs), [err for _, err in outcomes]
    folders = sorted((tmp_path / "td3").iterdir())
    assert [f.name for f in folders] == ["Hopper-Torque-v0_1", "Hopper-Torque-v0_2"]
    assert sorted(yaml.safe_load((f / "config.yml").read_text())["seed"] for f in folders) == [1, 2]
    for folder in folders:
        assert len(list(folder.glob("events.out.tfevents.*"))) == 1 and (folder / "final_model.zip").is_file()


def test_train_refuses_a_folder_that_holds_a_run_and_leaves_it_as_it_was(tmp_path):
    (tmp_path / "config.yml").write_text("a run's config\n")
    config = run_config("td3", "Hopper-Torque-v0", seed=0, overrides={"n_timesteps": 200})
    with pytest.raises(RunFolderTaken, match="already holds a run"):
        train(config, tmp_path, TrainOptions(eval_freq=-1, progress_bar=False))
    assert [p.name for p in tmp_path.iterdir()] == ["config.yml"]
    assert (tmp_path / "config.yml").read_text() == "a run's config\n"


def test_a_run_leaves_none_of_its_files_open(tmp_path):
    """A sweep's Ray worker trains trial after trial in one process: each run closes its progress.csv and
    TensorBoard events (it kept them open until the process ended)."""
    config = run_config("td3", "sb3_vic/Hopper-VariableGain-v0", seed=0, env_kwargs={"episode_duration": 0.2},
                        overrides={"n_timesteps": 200, "learning_starts": 100, "batch_size": 32})
    train(config, tmp_path / "run", TrainOptions(eval_freq=100, eval_episodes=1, progress_bar=False))
    fds = Path("/proc/self/fd")
    open_files = [str(fd.readlink()) for fd in fds.iterdir() if fd.is_symlink()]
    assert [path for path in open_files if str(tmp_path) in path] == []


def test_fast_implementations_are_the_default_unless_the_config_chooses():
    fast = with_fast_implementations({"policy": "MlpPolicy", "policy_kwargs": {"net_arch": [64]}})
    assert fast == {"policy": MlpPolicy, "policy_kwargs": {"net_arch": [64], "optimizer_kwargs": {"foreach": True}}}
    assert with_fast_implementations({})["policy_kwargs"] == {"optimizer_kwargs": {"foreach": True}}
    for own in ({"optimizer_kwargs": {"foreach": False, "eps": 1e-5}}, {"optimizer_kwargs": {"fused": True}}):
        assert with_fast_implementations({"policy_kwargs": own})["policy_kwargs"] == own
    assert with_fast_implementations({"policy_kwargs": {"optimizer_class": torch.optim.SGD}})["policy_kwargs"] == \
        {"optimizer_class": torch.optim.SGD}


@pytest.mark.parametrize("algo", [TD3, DDPG])
def test_fast_implementations_train_to_the_same_parameters_bit_for_bit(algo):
    def parameters(kwargs):
        model = algo(env=gym.make("sb3_vic/Hopper-VariableGain-v0"), learning_starts=100, batch_size=32, seed=0,
                     **kwargs)
        model.learn(300)
        return torch.cat([p.detach().flatten() for p in model.policy.parameters()])

    sb3 = {"policy": "MlpPolicy", "policy_kwargs": {"net_arch": [16, 16]}}
    assert torch.equal(parameters(sb3), parameters(with_fast_implementations(sb3)))


def test_training_mode_switch_reaches_every_actor_and_critic_module():
    policy = TD3("MlpPolicy", gym.make("sb3_vic/Hopper-VariableGain-v0"), policy_kwargs={"net_arch": [8]}).policy
    fast = TD3(MlpPolicy, gym.make("sb3_vic/Hopper-VariableGain-v0"), policy_kwargs={"net_arch": [8]}).policy
    for mode in (True, False, True):
        policy.set_training_mode(mode)
        fast.set_training_mode(mode)
        assert [m.training for m in fast.modules()] == [m.training for m in policy.modules()]


def run_cli(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "sb3_vic.train", *args], capture_output=True, text=True, cwd=cwd)


@pytest.mark.parametrize("args, message", [
    (["--algo", "td3", "--env", "sb3_vic/Hopper-VariableGian-v0"],
     "unknown env id 'sb3_vic/Hopper-VariableGian-v0'; close matches: sb3_vic/Hopper-VariableGain-v0"),
    (["--algo", "a2c", "--env", "sb3_vic/Hopper-Torque-v0"],
     "unknown algorithm 'a2c'; choose one of ddpg, td3, sac, tqc, crossq"),
    (["--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--env-kwargs", "kp:-1"], "unknown kwarg 'kp'"),
    (["--algo", "td3", "--env", "sb3_vic/Hopper-FixedGain-v0", "--env-kwargs", "kp:-1"], "kp must be finite and > 0"),
    (["--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--hyperparams", "frame_stack:4"],
     "does not support rl_zoo3's frame_stack"),
    (["--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--device", "banana"],
     "--device banana: Expected one of cpu, cuda"),
    (["--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--hyperparams", "foo:1"],
     "the hyperparameters do not build a TD3 model: unknown 'foo'; it takes action_noise, batch_size"),
    (["--algo", "ddpg", "--env", "sb3_vic/Hopper-Torque-v0", "--hyperparams",
      "policy_kwargs:dict(optimizer_kwargs=dict(foreach=True, fused=True))"], "cannot be `True` together"),
])
def test_cli_errors_are_one_line_without_traceback(args, message, tmp_path):
    result = run_cli(*args, "-f", str(tmp_path / "logs"))
    assert result.returncode != 0
    assert not (tmp_path / "logs").exists()  # no run folder for a run that cannot start
    assert "Traceback" not in result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and message in lines[0], result.stderr


def test_zero_evaluation_episodes_are_refused(tmp_path):
    """They gave NaN evaluations and numpy warnings, silently."""
    result = run_cli("--algo", "td3", "--backend", "sb3",
                     "--env", "Hopper-Torque-v0", "--eval-episodes", "0", "-f", str(tmp_path))
    assert result.returncode == 2 and "--eval-episodes must be >= 1, got 0" in result.stderr
    assert not any(tmp_path.iterdir())


def test_refused_hyperparameters_raise_value_error_from_python(tmp_path):
    config = run_config("td3", "Hopper-Torque-v0", seed=0, overrides={"foo": 1})
    with pytest.raises(ValueError, match="unknown 'foo'"):
        train(config, tmp_path, TrainOptions(eval_freq=-1, progress_bar=False))


def test_config_without_the_id_names_close_matches(tmp_path):
    conf = tmp_path / "mine.yml"
    conf.write_text("sb3_vic/Hopper-VariableGain-Tracking-v0:\n  n_timesteps: 100\n")
    result = run_cli("--algo", "td3", "--backend", "sb3",
                     "--env", "sb3_vic/Hopper-VariableGain-v0", "--conf-file", str(conf))
    assert result.returncode != 0 and "Traceback" not in result.stderr
    assert f"{conf} has no entry for sb3_vic/Hopper-VariableGain-v0; close matches: " \
           "sb3_vic/Hopper-VariableGain-Tracking-v0" in result.stderr


def test_rl_zoo3_trains_on_our_config_unchanged(tmp_path):
    pytest.importorskip("rl_zoo3")
    result = subprocess.run(
        [sys.executable, "-m", "rl_zoo3.train", "--algo", "td3", "--env", "sb3_vic/Hopper-VariableGain-v0",
         "--gym-packages", "sb3_vic", "--conf-file", str(ROOT / "zoo_configs" / "td3.yml"), "-n", "300",
         "--eval-freq", "-1", "-f", str(tmp_path), "--hyperparams", "learning_starts:100"],
        capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-3000:]
    assert list(tmp_path.rglob("*Hopper-VariableGain-v0.zip"))


def test_unknown_backend_is_a_one_line_error():
    result = run_cli("--algo", "td3", "--env", "sb3_vic/Hopper-Torque-v0", "--backend", "tf")
    assert result.returncode != 0 and "Traceback" not in result.stderr
    assert "unknown backend 'tf'; choose one of sb3, sbx" in result.stderr


def test_sbx_backend_trains_and_evaluates(tmp_path):
    pytest.importorskip("sbx")
    from sb3_vic.evaluate import main as evaluate

    main(["--algo", "td3", "--backend", "sbx", "--env", "sb3_vic/Hopper-VariableGain-v0", "-f", str(tmp_path),
          *SHORT])
    run = tmp_path / "td3" / "Hopper-VariableGain-v0_1"
    assert yaml.safe_load((run / "config.yml").read_text())["backend"] == "sbx"
    evaluate(["--model", str(run / "final_model.zip"), "--episodes", "1", "--out", str(tmp_path / "eval")])
    assert (tmp_path / "eval" / "metrics.json").exists()


@pytest.mark.parametrize("env_id, task, algo", [("sb3_vic/Hopper-VariableGain-v0", "Hopper", "td3"),
                                                ("sb3_vic/KukaCircleHeight-FixedGain-v0", "KukaCircleHeight", "sac")])
@pytest.mark.slow
def test_algo_may_be_left_out_and_the_default_is_recorded_and_announced(tmp_path, env_id, task, algo):
    result = run_cli("--env", env_id, *SHORT, "--eval-freq", "-1", "--env-kwargs", "episode_duration:0.2",
                     "-f", str(tmp_path))
    assert result.returncode == 0, result.stderr
    backend = robot_class(env_id).default_backend
    if backend == "sbx" and not sbx_installed():
        backend = "sb3"
    assert result.stdout.splitlines()[:2] == [f"algo: {algo}, the default for {task}",
                                              f"backend: {backend}, the default for {task}"]
    (run,) = (tmp_path / algo).iterdir()
    config = yaml.safe_load((run / "config.yml").read_text())
    assert (config["algo"], config["backend"]) == (algo, backend)


def test_the_default_budget_is_announced_with_the_time_it_takes_here():
    args = build_parser().parse_args(["--env", "sb3_vic/Hopper-VariableGain-v0"])
    config, notes = resolve_config(args)
    steps = int(config["hyperparams"]["n_timesteps"])
    minutes = robot_class("sb3_vic/Hopper-VariableGain-v0").default_run_minutes[config["backend"]]
    assert notes[-1] == f"budget: {steps} env steps, from td3.yml; about {minutes:.0f} minutes on a 2-core CPU " \
                        "(-n to change it)"
    args = build_parser().parse_args(["--env", "sb3_vic/Hopper-VariableGain-v0", "-n", "500"])
    assert not any(note.startswith("budget") for note in resolve_config(args)[1])


@pytest.mark.parametrize("env_id", ["sb3_vic/KukaCircleHeight-VariableGain-v0", "sb3_vic/Hopper-VariableGain-v0"])
def test_without_sbx_each_robot_falls_back_to_sb3_and_says_how_to_get_sbx(monkeypatch, env_id):
    """The base install (no JAX) still trains: the hopper's and the arm's default backend is SBX where installed."""
    from sb3_vic import algos

    assert robot_class(env_id).default_backend == "sbx"
    monkeypatch.setattr(algos, "sbx_installed", lambda: False)
    backend, reason = algos.default_backend(env_id)
    assert backend == "sb3" and 'pip install "sb3_vic[sbx]"' in reason


def test_an_explicit_algo_overrides_the_default_and_resume_keeps_the_recorded_one(tmp_path):
    main(["--algo", "ddpg", "--backend", "sb3",
          "--env", "sb3_vic/Hopper-Torque-v0", *SHORT, "--eval-freq", "-1", "-f", str(tmp_path),
          "--env-kwargs", "episode_duration:0.2", "--checkpoint-freq", "200"])
    run = tmp_path / "ddpg" / "Hopper-Torque-v0_1"
    # as if a 600-step run had been killed after its checkpoint at step 400
    config = yaml.safe_load((run / "config.yml").read_text())
    config["hyperparams"]["n_timesteps"] = 600
    (run / "config.yml").write_text(yaml.safe_dump(config))
    (run / "final_model.zip").unlink()
    result = run_cli("--resume", str(run), "--no-progress", "--eval-freq", "-1")
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[0] == "algo: ddpg, recorded in the run's config.yml"
    assert DDPG.load(run / "final_model.zip").num_timesteps == 600


@pytest.mark.slow
def test_clis_start_quietly_without_the_pybullet_banner():
    for module in ("sb3_vic.train", "sb3_vic.evaluate", "sb3_vic.sweep", "sb3_vic.report", "sb3_vic.scripted"):
        result = subprocess.run([sys.executable, "-m", module, "--help"], capture_output=True, text=True, cwd=ROOT)
        assert result.returncode == 0 and result.stdout.startswith("usage: ") and result.stderr == "", module
    script = "import sb3_vic, pybullet; print(pybullet.isNumpyEnabled() in (0, 1))"
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert result.stdout == "True\n" and result.stderr == ""


def test_every_packaged_config_has_an_entry_for_every_id():
    from sb3_vic.config import ALGOS, entry_for, load_config, packaged_config
    from sb3_vic.registration import register_envs, registered_ids

    register_envs()
    for algo in ALGOS:
        config = load_config(packaged_config(algo))
        for env_id in registered_ids():
            assert entry_for(config, env_id, algo)["n_timesteps"] > 0


@pytest.mark.parametrize("algo", ["sac", "tqc", "crossq"])
def test_sample_efficient_learners_train_from_their_zoo_entries(tmp_path, algo):
    from sb3_contrib import TQC, CrossQ
    from stable_baselines3 import SAC

    main(["--algo", algo, "--backend", "sb3", "--env", "sb3_vic/KukaCircleHeight-VariableGain-v0", "-f", str(tmp_path),
          *SHORT, "--eval-freq", "-1", "--env-kwargs", "episode_duration:0.5", "target_map:nominal", "target_span:0.5"])
    run = tmp_path / algo / "KukaCircleHeight-VariableGain-v0_1"
    model = {"sac": SAC, "tqc": TQC, "crossq": CrossQ}[algo].load(run / "final_model.zip")
    assert model.num_timesteps == 400 and yaml.safe_load((run / "config.yml").read_text())["algo"] == algo


def test_a_budget_at_or_below_learning_starts_is_warned_in_one_line_naming_both():
    """The docs' ``-n 3000`` against the entry's ``learning_starts: 5000`` made zero gradient updates silently."""
    from sb3_vic.training import budget_warnings

    args = build_parser().parse_args(["--env", "sb3_vic/Hopper-VariableGain-v0", "-n", "3000"])
    config, _ = resolve_config(args)
    assert config["hyperparams"]["learning_starts"] == 5000
    warning, note = budget_warnings(config, 10000)
    assert warning.startswith("warning: the budget (3000 env steps) is at or below learning_starts (5000)")
    assert "no gradient update" in warning and "\n" not in warning
    assert note == "note: --eval-freq 10000 is above the budget (3000 env steps): the run is evaluated once, at its end"
    config["hyperparams"]["n_timesteps"] = 6000
    assert budget_warnings(config, 5000) == []
    del config["hyperparams"]["learning_starts"]  # the learner's own default (SB3's TD3: 100)
    config["hyperparams"]["n_timesteps"] = 100
    assert "learning_starts (100)" in budget_warnings(config, -1)[0]
