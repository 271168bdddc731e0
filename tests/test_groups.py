"""Several seeds in one process (sb3_vic.groups): the same updates as SBX's own, the same learning as a seed
trained alone, the same files as a single run, resume after Ctrl-C and kill -9, and one-line refusals."""

import json
import pickle
import signal
import subprocess
import sys

import jax
import numpy as np
import pytest
import yaml
from conftest import default_sigint
from test_robustness import wait_until

from sb3_vic import groups
from sb3_vic.config import ConfigError
from sb3_vic.runs import checkpoints, read_run_config
from sb3_vic.training import StopOnSignal, TrainOptions, new_model, run_config, train

sbx = pytest.importorskip("sbx")

ENV = "sb3_vic/Hopper-VariableGain-v0"
SHORT = {"episode_duration": 0.2}  # 125-step episodes: evaluations and resets come often
LEARNING_STARTS = 100


def config_of(algo: str, seed: int, n_timesteps: int) -> dict:
    return run_config(algo, ENV, seed, None, {"n_timesteps": n_timesteps, "learning_starts": LEARNING_STARTS,
                                             "batch_size": 64}, SHORT, "sbx")


def max_difference(a, b) -> float:
    return max(float(np.abs(np.asarray(x) - np.asarray(y)).max()) for x, y in zip(jax.tree.leaves(a),
                                                                                  jax.tree.leaves(b)))


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["td3", "sac"])
def test_one_group_update_equals_sbxs_own_update_for_each_seed(algo):
    """Three seeds' train states, batches and keys: the group's one vmapped update against each model's
    own SBX ``train`` on the same batch (NumPy's global RNG seeded alike, so that both sample it)."""
    from stable_baselines3.common.env_util import make_vec_env

    models = []
    for seed in range(3):
        config = config_of(algo, seed, 150)
        model = new_model(config, make_vec_env(ENV, seed=seed, env_kwargs=SHORT))
        model.learn(150)  # past learning_starts: buffers and states of their own
        models.append(model)
    before = [(m.policy.qf_state, m.policy.actor_state, getattr(m, "ent_coef_state", None), m.key, m._n_updates)
              for m in models]
    batches = []
    for k, model in enumerate(models):
        np.random.seed(100 + k)
        batches.append(groups.sample_batch(model, 1))
    group = groups.Group(models)
    group.update(np.ones(3, bool), batches, 1)
    for k, model in enumerate(models):
        group.sync(k)
        grouped = (model.policy.qf_state.params, model.policy.actor_state.params, model.key,
                   getattr(model, "ent_coef_state", None))
        model.policy.qf_state, model.policy.actor_state, ent_coef_state, model.key, model._n_updates = before[k]
        if ent_coef_state is not None:
            model.ent_coef_state = ent_coef_state
        np.random.seed(100 + k)
        model.train(gradient_steps=1, batch_size=model.batch_size)
        alone = (model.policy.qf_state.params, model.policy.actor_state.params, model.key,
                 getattr(model, "ent_coef_state", None))
        assert max_difference(grouped, alone) < 1e-6  # measured: below 1e-6 (issue 43 found 7e-9 for the critic)
        assert max_difference(before[k][0].params, alone[0]) > 1e-4  # the update did change the critic


def replay(run_dir):
    with open(next((run_dir / "checkpoint").glob("step_*")) / "replay_buffer.pkl", "rb") as file:
        return pickle.load(file)


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["td3", "sac"])
def test_a_seed_in_a_group_follows_the_seed_trained_alone(tmp_path, algo):
    """Seed 1 of a group of seeds 0 and 1 against seed 1 alone: the same transitions (its own env, action
    space and NumPy noise, not seed 0's) and, after 20 updates, the same networks to 1e-5. Not bit for bit:
    the batched matrix products of jax.vmap round differently from one seed's (1e-7 after one update),
    and the hopper's contacts then amplify any difference, as they would any change of float order."""
    n = LEARNING_STARTS + 20
    # one evaluation, at the last step: its best_model.zip shows the states the group wrote back before it
    options = TrainOptions(eval_freq=n, eval_episodes=1, checkpoint_freq=n, progress_bar=False, device="cpu")
    members = groups.group_runs(config_of(algo, 0, n), [0, 1], [tmp_path / "g0", tmp_path / "g1"])
    assert groups.train_group(members, options)
    assert train(config_of(algo, 1, n), tmp_path / "alone", options)
    grouped, alone = replay(tmp_path / "g1"), replay(tmp_path / "alone")
    other = replay(tmp_path / "g0")
    steps = grouped.size()
    assert steps == alone.size() == n - 1
    for name in ("observations", "actions", "rewards"):  # the random phase, bit for bit
        np.testing.assert_array_equal(getattr(grouped, name)[:LEARNING_STARTS],
                                      getattr(alone, name)[:LEARNING_STARTS])
    np.testing.assert_allclose(grouped.actions[:steps], alone.actions[:steps], atol=1e-5)
    assert np.abs(other.actions[:steps] - alone.actions[:steps]).max() > 0.1  # seed 0 is another seed
    cls = {"td3": sbx.TD3, "sac": sbx.SAC}[algo]
    grouped_model, alone_model = cls.load(tmp_path / "g1" / "final_model.zip"), cls.load(tmp_path / "alone" /
                                                                                          "final_model.zip")
    assert grouped_model.num_timesteps == alone_model.num_timesteps == n
    assert max_difference(grouped_model.policy.actor_state.params, alone_model.policy.actor_state.params) < 1e-5
    assert max_difference(grouped_model.policy.qf_state.params, alone_model.policy.qf_state.params) < 1e-5
    grouped_best, alone_best = cls.load(tmp_path / "g1" / "best_model.zip"), cls.load(tmp_path / "alone" /
                                                                                       "best_model.zip")
    assert max_difference(grouped_best.policy.actor_state.params, alone_best.policy.actor_state.params) < 1e-5


def cli(*args: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sb3_vic.train", *args], capture_output=True, text=True, **kwargs)


FLAGS = ["--env", ENV, "--no-progress", "--env-kwargs", "episode_duration:0.2",
         "--hyperparams", f"learning_starts:{LEARNING_STARTS}", "batch_size:64"]


@pytest.mark.slow
def test_grouped_seeds_each_write_a_complete_run_folder_that_evaluates(tmp_path):
    result = cli(*FLAGS, "--seeds", "4", "7", "-n", "400", "--eval-freq", "200", "--eval-episodes", "2",
                 "--checkpoint-freq", "200", "-f", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert "backend: sbx, which --seeds trains on" in result.stdout
    runs = [tmp_path / "td3" / "Hopper-VariableGain-v0_1", tmp_path / "td3" / "Hopper-VariableGain-v0_2"]
    for seed, run in zip([4, 7], runs):
        config = read_run_config(run)
        assert config["seed"] == seed and config["backend"] == "sbx"
        assert config["group"] == {"seeds": [4, 7], "runs": [r.name for r in runs]}
        for name in ("progress.csv", "evaluations.npz", "best_model.zip", "final_model.zip"):
            assert (run / name).is_file(), name
        assert list(run.glob("events.out.tfevents.*"))
        assert [steps for steps, _ in checkpoints(run)] == [400]
        assert np.load(run / "evaluations.npz")["timesteps"].tolist() == [200, 400]
        evaluated = subprocess.run([sys.executable, "-m", "sb3_vic.evaluate", "--model", str(run / "best_model.zip"),
                                    "--episodes", "1"], capture_output=True, text=True)
        assert evaluated.returncode == 0, evaluated.stderr
    assert sbx.TD3.load(runs[0] / "final_model.zip").num_timesteps == 400


@pytest.mark.slow
def test_a_group_resumes_after_ctrl_c_and_after_kill_9(tmp_path):
    args = [sys.executable, "-m", "sb3_vic.train", *FLAGS, "--seeds", "0-1", "-n", "900", "--eval-freq", "300",
            "--eval-episodes", "1", "--checkpoint-freq", "300", "-f", str(tmp_path)]
    runs = [tmp_path / "td3" / "Hopper-VariableGain-v0_1", tmp_path / "td3" / "Hopper-VariableGain-v0_2"]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_sigint)
    wait_until(lambda: all(checkpoints(run) for run in runs), proc)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate()
    assert proc.returncode != 0 and "Traceback" not in err
    assert f"continue the group with: python -m sb3_vic.train --resume {runs[0]}" in err
    stopped = [checkpoints(run)[-1][0] for run in runs]
    assert stopped[0] == stopped[1] and 300 <= stopped[0] < 900  # both stopped at the same env step

    # resumed, then killed after its next periodic checkpoint: SIGKILL leaves only that one
    proc = subprocess.Popen([sys.executable, "-m", "sb3_vic.train", "--resume", str(runs[1]), "--no-progress",
                             "--eval-freq", "300", "--eval-episodes", "1", "--checkpoint-freq", "300"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_until(lambda: all(checkpoints(run)[-1][0] == 600 for run in runs), proc)
    proc.kill()
    proc.communicate()
    assert proc.returncode == -signal.SIGKILL
    assert cli("--resume", str(runs[0]), "--no-progress", "--eval-freq", "300", "--eval-episodes", "1",
               "--checkpoint-freq", "300").returncode == 0
    for run in runs:
        assert sbx.TD3.load(run / "final_model.zip").num_timesteps == 900
        assert np.load(run / "evaluations.npz")["timesteps"].tolist() == [300, 600, 900]  # none lost, none twice


def test_a_signal_reaches_the_seeds_of_a_group_only_between_two_lockstep_steps():
    """A signal that came while seed 0 had stepped and seed 1 not yet stopped them a step apart (304 and 303 in
    the test above, under load); held until the next lockstep step, it stops every seed at the same one."""
    stops = [StopOnSignal(), StopOnSignal()]
    held = groups.LockstepSignal(stops)
    held.release()
    assert [stop.signal for stop in stops] == [None, None]
    held.handle(signal.SIGINT, None)
    assert [stop.signal for stop in stops] == [None, None]  # mid-step: no seed sees it yet
    held.release()
    assert [stop.signal for stop in stops] == [signal.SIGINT, signal.SIGINT]


@pytest.mark.parametrize("args, message", [
    (["--seeds", "1", "2", "1"], "--seeds names seed 1 more than once: each seed is one run"),
    (["--seeds", "5-2"], "--seeds takes non-negative integers and ranges FIRST-LAST with FIRST <= LAST"),
    (["--seeds", "two"], "--seeds takes non-negative integers"),
    (["--seeds", "0", "1", "--backend", "sb3"], "--seeds asks for seeds trained in one process, which only "
                                                "td3 on sbx, ddpg on sbx, sac on sbx can do, not td3 on sb3: "
                                                'use backend sbx (pip install "sb3_vic[sbx]"), or drop --seeds'),
    (["--seeds", "0", "1", "--algo", "tqc", "--backend", "sbx"],
     "can do, not tqc on sbx: use ddpg or sac or td3, or drop --seeds"),
    (["--seeds", "0-9", "--hyperparams", "buffer_size:100000000000"], "a group of 10 seeds needs about"),
])
def test_bad_seed_groups_are_one_line_errors(tmp_path, args, message):
    result = cli("--env", ENV, "-f", str(tmp_path), *args)
    assert result.returncode != 0
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], result.stderr
    assert not (tmp_path / "td3").exists() and not (tmp_path / "tqc").exists()  # nothing was written


def test_an_empty_seed_list_is_refused_by_the_parser():
    result = cli("--env", ENV, "--seeds")
    assert result.returncode == 2 and "argument --seeds: expected at least one argument" in result.stderr


def test_the_memory_check_names_the_estimate_and_what_fits():
    with pytest.raises(ConfigError, match=r"a group of 20 seeds needs about 18.6 GiB for its replay buffers "
                                          r"\(954 MiB a seed\) and 8.0 GiB may be used .*at most 8 seeds fit"):
        groups.check_memory(1_000_000_000, 20, 10 * 2**30)
    groups.check_memory(1_000_000_000, 8, 10 * 2**30)  # 7.5 GiB fits in 8


def test_the_replay_estimate_is_what_sb3_allocates():
    """The estimate from the config and the env's spaces against the buffer SB3 really allocates."""
    from stable_baselines3.common.env_util import make_vec_env

    config = run_config("td3", ENV, 0, None, {"buffer_size": 5000}, {}, "sbx")
    model = new_model(config, make_vec_env(ENV, seed=0))
    buffer = model.replay_buffer
    allocated = sum(getattr(buffer, name).nbytes for name in ("observations", "next_observations", "actions",
                                                              "rewards", "dones", "timeouts"))
    assert groups.replay_bytes_estimate(config) == allocated


def group_sweep(tmp_path, env_kwargs, seeds):
    return {"out": str(tmp_path / "sweep"), "algo": "td3", "backend": "sbx", "n_timesteps": 300, "seeds": seeds,
            "eval_freq": 150, "eval_episodes": 1, "seeds_per_process": 2,
            "arms": [{"env": "sb3_vic/Hopper-FixedGain-v0", "env_kwargs": {**env_kwargs, "episode_duration": 0.5},
                      "hyperparams": {"learning_starts": LEARNING_STARTS, "batch_size": 32}}]}


@pytest.mark.slow
def test_a_sweep_trains_an_arms_seeds_in_groups_and_resumes_and_reports_them_as_any(tmp_path):
    pytest.importorskip("ray")
    from sb3_vic.report import report
    from sb3_vic.sweep import expand, processes, run_sweep

    sweep = group_sweep(tmp_path, {"kp": 5.0}, [0, 1, 2])
    assert run_sweep(sweep, max_workers=2) == {"total": 3, "skipped": 0, "done": 3, "failed": 0, "not_started": 0}
    trials = sorted((tmp_path / "sweep" / "trials").iterdir())
    results = [json.loads((trial / "result.json").read_text()) for trial in trials]
    assert [r["seed"] for r in results] == [0, 1, 2]
    assert results[0]["group"] == results[1]["group"] == [trials[0].name, trials[1].name]  # seeds 0-1 together
    assert "group" not in results[2]  # seed 2 trained alone: 3 seeds, 2 a process
    config = read_run_config(trials[0] / "attempt_1")
    assert config["group"] == {"seeds": [0, 1], "trials": [trials[0].name, trials[1].name]}
    assert run_sweep(sweep, max_workers=2)["skipped"] == 3  # resume skips them
    stats = json.loads((report(tmp_path / "sweep") / "stats.json").read_text())
    assert [arm["n"] for arm in stats["arms"]] == [3]  # the report reads the three folders as any
    assert [len(unit) for unit in processes(expand(sweep), 2)] == [2, 1]


def test_a_group_that_fails_fails_each_of_its_trials_and_is_retried_as_a_group(tmp_path):
    pytest.importorskip("ray")
    from sb3_vic.sweep import run_sweep

    counts = run_sweep(group_sweep(tmp_path, {"kp": -1.0}, [0, 1]), max_workers=2)
    assert counts["done"] == 0 and counts["failed"] == 2
    failures = [json.loads(line) for line in (tmp_path / "sweep" / "failures.jsonl").read_text().splitlines()]
    assert sorted((f["seed"], f["attempt"]) for f in failures) == [(0, 1), (0, 2), (1, 1), (1, 2)]
    assert all("kp must be finite and > 0" in f["error"] for f in failures)


def test_seeds_per_process_is_refused_for_a_learner_that_cannot_group(tmp_path):
    from sb3_vic.sweep import load_sweep

    path = tmp_path / "sweep.yml"
    path.write_text(yaml.safe_dump({**group_sweep(tmp_path, {}, [0, 1]), "backend": "sb3"}))
    with pytest.raises(ConfigError, match="seeds_per_process 2 asks for seeds trained in one process, "
                                          "which only .* can do, not td3 on sb3"):
        load_sweep(path)


def test_an_sbx_release_outside_the_tested_bound_is_refused_in_one_line():
    """groups calls SBX's private _train: a minor release may change it, so --seeds refuses a release it was not
    tested on instead of training wrong; the bound is pyproject.toml's."""
    import re
    from pathlib import Path

    from sb3_vic.groups import SBX_SUPPORTED, check_sbx_version, sbx_version

    low, high = SBX_SUPPORTED
    pyproject = (Path(__file__).resolve().parents[1] / "pyproject.toml").read_text()
    assert set(re.findall(r'"sbx-rl([^"]*)"', pyproject)) == {f">={low},<{high}"}
    check_sbx_version(sbx_version())  # what CI installs lies inside the bound
    for outside in ("0.27.1", high, "1.0.0"):
        with pytest.raises(ConfigError, match=rf"^--seeds needs sbx-rl>={low},<{high}, .* but sbx-rl {outside} is "
                                              r"installed: pip install"):
            check_sbx_version(outside)
    with pytest.raises(ConfigError, match="SBX, which is not installed"):
        check_sbx_version(None)
