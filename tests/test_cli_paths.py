"""Command-line paths the other files leave out: vectorised training and its checkpoints, the SBX backend end to
end, export of every learner and its flags, evaluate without a run folder and with kwargs over the run's, the
arm's reality gap, ``report --solved`` and the sweep's command line (its out folder, workers, exit code on
failures and Ctrl-C)."""

import json
import signal
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import onnxruntime
import pytest
import yaml
from conftest import default_sigint
from stable_baselines3 import TD3

from sb3_vic.algos import algo_class
from sb3_vic.evaluate import main as evaluate
from sb3_vic.export import main as export
from sb3_vic.report import main as report
from sb3_vic.runs import checkpoints
from sb3_vic.train import main as train

ROOT = Path(__file__).resolve().parents[1]
TINY = ["--no-progress", "--hyperparams", "learning_starts:100", "batch_size:32", "policy_kwargs:dict(net_arch=[16])"]
HOPPER = "sb3_vic/Hopper-VariableGain-v0"


def set_budget(run: Path, n_timesteps: int) -> None:
    """As if the run had been asked for ``n_timesteps`` and killed after its last checkpoint."""
    config = yaml.safe_load((run / "config.yml").read_text())
    config["hyperparams"]["n_timesteps"] = n_timesteps
    (run / "config.yml").write_text(yaml.safe_dump(config))
    (run / "final_model.zip").unlink()


def test_n_envs_2_counts_env_steps_across_both_checkpoints_on_multiples_and_resumes(tmp_path):
    train(["--algo", "td3", "--backend", "sb3", "--env", HOPPER, "-n", "800", "-f", str(tmp_path), *TINY,
           "n_envs:2", "--eval-freq", "400", "--eval-episodes", "1", "--checkpoint-freq", "300",
           "--env-kwargs", "episode_duration:0.3"])
    run = tmp_path / "td3" / "Hopper-VariableGain-v0_1"
    ((steps, folder),) = checkpoints(run)  # the latest periodic one: 600, two envs adding two steps a call
    assert steps == 600 and TD3.load(folder / "model.zip").num_timesteps == 600
    assert TD3.load(run / "final_model.zip").num_timesteps == 800
    assert np.load(run / "evaluations.npz")["timesteps"].tolist() == [400, 800]  # every 400 env steps, not calls
    set_budget(run, 1000)
    train(["--resume", str(run), "--no-progress", "--eval-freq", "400", "--eval-episodes", "1"])
    assert TD3.load(run / "final_model.zip").num_timesteps == 1000  # from 600, the checkpoint
    assert np.load(run / "evaluations.npz")["timesteps"].tolist() == [400, 800]  # 800 made again, not twice


@pytest.mark.slow
def test_sbx_trains_resumes_evaluates_and_exports(tmp_path, capsys):
    pytest.importorskip("sbx")
    from sbx import SAC

    arm = "sb3_vic/KukaCircleHeight-VariableGain-v0"
    train(["--env", arm, "-n", "400", "-f", str(tmp_path), *TINY, "--eval-freq", "200", "--eval-episodes", "1",
           "--checkpoint-freq", "200", "--env-kwargs", "episode_duration:0.4"])  # the arm's default backend
    run = tmp_path / "sac" / "KukaCircleHeight-VariableGain-v0_1"
    assert yaml.safe_load((run / "config.yml").read_text())["backend"] == "sbx"
    set_budget(run, 600)
    train(["--resume", str(run), "--no-progress", "--eval-freq", "200", "--eval-episodes", "1"])
    assert SAC.load(run / "final_model.zip").num_timesteps == 600
    evaluate(["--model", str(run / "final_model.zip"), "--episodes", "1", "--out", str(tmp_path / "eval")])
    metrics = json.loads((tmp_path / "eval" / "metrics.json").read_text())
    assert "circle_error" in metrics["KukaCircleHeight-VariableGain-v0_1"]["mean"]
    export([str(run)])  # the arm's default run exports too (its actor rebuilt in PyTorch)
    assert sorted(p.name for p in (run / "export").iterdir()) == ["policy.json", "policy.onnx", "policy.pt"]


@pytest.mark.parametrize("algo", ["ddpg", "tqc", "crossq"])
def test_export_of_each_learner_writes_its_files_from_the_chosen_model_into_the_chosen_folder(tmp_path, algo, capsys):
    train(["--algo", algo, "--backend", "sb3", "--env", HOPPER, "-n", "300", "-f", str(tmp_path), *TINY,
           "--eval-freq", "150", "--eval-episodes", "1", "--env-kwargs", "episode_duration:0.3"])
    run = tmp_path / algo / "Hopper-VariableGain-v0_1"
    learner = algo_class(algo)
    env = gym.make(HOPPER)
    learner("MlpPolicy", env, seed=123).save(run / "other.zip")  # a model that acts unlike final_model.zip
    env.close()
    out = tmp_path / "exported"
    export([str(run), "--model", "other.zip", "--out", str(out)])
    assert capsys.readouterr().out.strip().endswith(f"to {out}")
    about = json.loads((out / "policy.json").read_text())
    assert about["model"] == "other.zip" and (out / "policy.onnx").is_file()
    # the exported policy acts as the chosen model does (an episode's first step passes the filter unchanged)
    obs = np.random.default_rng(0).normal(size=(1, 6)).astype(np.float32)
    session = onnxruntime.InferenceSession(str(out / "policy.onnx"))
    (action,) = session.run(["action"], {"obs": obs, "q": np.zeros((1, 2)), "action_prev": np.full((1, 4), np.nan)})
    chosen, final = (learner.load(run / name, device="cpu").predict(obs, deterministic=True)[0]
                     for name in ("other.zip", "final_model.zip"))
    np.testing.assert_allclose(action, chosen, atol=1e-5)
    assert not np.allclose(chosen, final, atol=1e-3)
    assert not (run / "export").exists()
    with pytest.raises(SystemExit, match="no_such.zip"):
        export([str(run), "--model", "no_such.zip"])


def test_evaluate_a_model_without_its_run_folder_and_kwargs_over_the_runs(tmp_path):
    from sb3_vic.evaluation import load_policy

    train(["--algo", "td3", "--backend", "sb3", "--env", HOPPER, "-n", "200", "-f", str(tmp_path), *TINY,
           "--eval-freq", "-1", "--env-kwargs", "episode_duration:0.3", "kp_range:[1.0,8.0]"])
    model = tmp_path / "td3" / "Hopper-VariableGain-v0_1" / "final_model.zip"
    # the run's kwargs, with one given on top: the episode lengthens, the run's kp range stays
    _, _, kwargs, _ = load_policy(model, None, {"episode_duration": 0.5})
    assert kwargs["episode_duration"] == 0.5 and kwargs["kp_range"] == [1.0, 8.0]
    evaluate(["--model", str(model), "--episodes", "1", "--out", str(tmp_path / "a"),
              "--env-kwargs", "episode_duration:0.5"])
    evaluated = json.loads((tmp_path / "a" / "metrics.json").read_text())["Hopper-VariableGain-v0_1"]
    (episode,) = evaluated["episodes"]
    # the command's episodes ran with the kwarg on top: 0.5 s (31 steps of 16 ms), not the run's 0.3 s
    assert evaluated["episode_seconds"] == [pytest.approx(0.5, abs=0.016)]
    lone = tmp_path / "lone" / "policy.zip"  # a model copied away from its config.yml
    lone.parent.mkdir()
    lone.write_bytes(model.read_bytes())
    with pytest.raises(SystemExit, match=f"no config.yml beside {lone}: pass --env"):
        evaluate(["--model", str(lone), "--episodes", "1"])
    _, _, lone_kwargs, _ = load_policy(lone, HOPPER, {})
    assert lone_kwargs == {}  # the id's own defaults
    evaluate(["--model", str(lone), "--env", HOPPER, "--episodes", "1", "--out", str(tmp_path / "b")])
    (lone_episode,) = json.loads((tmp_path / "b" / "metrics.json").read_text())["lone"]["episodes"]
    assert lone_episode.keys() == episode.keys()


def test_the_arms_reality_gap_runs_every_condition_of_the_robot(tmp_path):
    from sb3_vic.envs import KukaCircleEnv

    train(["--algo", "td3", "--backend", "sb3", "--env", "sb3_vic/KukaCircleHeight-VariableGain-v0", "-n", "200",
           "-f", str(tmp_path), *TINY, "--eval-freq", "-1", "--env-kwargs", "episode_duration:0.4"])
    run = tmp_path / "td3" / "KukaCircleHeight-VariableGain-v0_1"
    evaluate(["--model", str(run / "final_model.zip"), "--episodes", "1", "--reality-gap", "--out", str(tmp_path)])
    conditions = json.loads((tmp_path / "reality_gap.json").read_text())["conditions"]
    assert list(conditions) == ["ideal", *KukaCircleEnv.reality_gaps]
    assert conditions["motor 80 %"]["overrides"] == {"actuator": {"strength": 0.8}}
    assert all(np.isfinite(c["mean"]["circle_error"]) for c in conditions.values())


def test_report_solved_overrides_the_sweeps_threshold(tmp_path, capsys):
    from test_sweep import fixture_sweep

    root = fixture_sweep(tmp_path, {"A": [1.0, 2.0, 3.0, 10.0]})  # the sweep's threshold is 3
    report([str(root)])
    assert "solved (score >= 3)" in (root / "report" / "report.md").read_text()
    assert "| 50% |" in (root / "report" / "report.md").read_text()  # 3 and 10 of 1, 2, 3 and 10
    report([str(root), "--solved", "2"])
    text = (root / "report" / "report.md").read_text()
    assert "solved (score >= 2)" in text and "| 75% |" in text  # 2, 3 and 10
    assert capsys.readouterr().out.strip().endswith(f"wrote {root / 'report'}")


SWEEP = """out: {out}
algo: td3
n_timesteps: 300
seeds: [0]
eval_freq: 150
eval_episodes: 1
arms:
  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {{kp: {kp}, episode_duration: 0.3}}
    hyperparams: {{learning_starts: 100, batch_size: 32}}
"""


def sweep_cli(config: Path, *flags: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "sb3_vic.sweep", str(config), *flags], cwd=ROOT, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=default_sigint)


@pytest.mark.slow
def test_the_sweep_command_line_takes_out_and_workers_and_exits_1_on_a_failed_trial(tmp_path):
    config = tmp_path / "sweep.yml"
    # kp 10's arm builds its env (the sweep checks every arm's env before it starts) but not its learner
    config.write_text(SWEEP.format(out=tmp_path / "ignored", kp="5.0") + """  - env: sb3_vic/Hopper-FixedGain-v0
    env_kwargs: {kp: 10.0, episode_duration: 0.3}
    hyperparams: {learning_starts: 100, batch_size: 32, learning_rate: -1.0}
""")
    proc = sweep_cli(config, "--out", str(tmp_path / "given"), "--max-workers", "1")
    out, err = proc.communicate()
    assert proc.returncode == 1, err
    assert out.strip().splitlines()[-1] == (f"1 trials done, 0 skipped (finished before), 1 failed "
                                            f"(see {tmp_path / 'given' / 'failures.jsonl'})")
    assert not (tmp_path / "ignored").exists()
    (failure,) = [json.loads(line) for line in (tmp_path / "given" / "failures.jsonl").read_text().splitlines()
                  if json.loads(line).get("final")] or [None]
    assert failure is None or "learning rate" in failure["error"]


@pytest.mark.slow
def test_sigusr1_lets_the_running_trial_finish_and_starts_no_more(tmp_path):
    """For a session or an allocation about to end: the trial running when SIGUSR1 comes finishes and is kept,
    the ones after it never start."""
    config = tmp_path / "sweep.yml"
    config.write_text(SWEEP.format(out=tmp_path / "out", kp="[5.0, 10.0, 20.0]"))
    proc = sweep_cli(config, "--max-workers", "1")
    trials = tmp_path / "out" / "trials"
    while len(list(trials.glob("*/result.json"))) < 1:  # the first has finished, so the second has started
        assert proc.poll() is None, proc.stderr.read()
        subprocess.run(["sleep", "0.1"])
    subprocess.run(["sleep", "1"])
    proc.send_signal(signal.SIGUSR1)
    _, err = proc.communicate()
    assert proc.returncode == 130, err
    assert f"kill -USR1 {proc.pid} lets the running trials finish" in err
    assert err.strip().splitlines()[-1] == ("stopped on request: 2 trials done, 0 failed, 1 not started; run the "
                                            "same command again to run them")
    finished = sorted(path.parent.name for path in trials.glob("*/result.json"))
    assert [name.split("kp=")[1].split("__")[0] for name in finished] == ["10.0", "5.0"]


def test_ctrl_c_stops_the_sweep_and_says_how_to_resume(tmp_path):
    config = tmp_path / "sweep.yml"
    config.write_text(SWEEP.format(out=tmp_path / "out", kp="[5.0]").replace("n_timesteps: 300",
                                                                            "n_timesteps: 100000"))
    proc = sweep_cli(config, "--max-workers", "1")
    started = tmp_path / "out" / "sweep.yml"
    while not started.exists():  # the sweep has checked its trials and starts Ray (it writes sweep.yml just before)
        assert proc.poll() is None, proc.stderr.read()
        subprocess.run(["sleep", "0.1"])
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate()
    assert proc.returncode == 130
    assert err.strip().splitlines()[-1] == (f"interrupted: 0 finished trials kept in {tmp_path / 'out'}; run the "
                                            "same command again to resume")
