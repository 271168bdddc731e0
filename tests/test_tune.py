"""sb3_vic.tune: per-arm Ray Tune + Optuna + ASHA searches with an equal budget, written as zoo entries."""

import os
import shutil
import signal
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from sb3_vic.config import ConfigError, parse_value
from sb3_vic.training import run_config, zoo_entry
from sb3_vic.tune import load_tune_config, main, run_tuning

REPO = Path(__file__).resolve().parents[1]
CONFIG = """out: {out}
algo: td3
n_timesteps: 400
trials: 2
eval_freq: 200
eval_episodes: 1
grace_period: 200
arms:
  - env: sb3_vic/Hopper-FixedGain-v0
search:
  learning_rate: {{loguniform: [1.0e-4, 3.0e-3]}}
  net_arch: {{choice: [[16, 16], [64, 64], [128, 128]]}}
  learning_starts: {{choice: [100, 5000]}}
"""


def write(tmp_path, text):
    path = tmp_path / "tune.yml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("change, match", [
    (("learning_rate: {loguniform", "lr: {loguniform"), "unknown hyperparameter 'lr'; tunable are learning_rate"),
    (("[1.0e-4, 3.0e-3]", "[3.0e-3, 1.0e-4]"), r"the range \[0.003, 0.0001\] is empty"),
    (("[1.0e-4, 3.0e-3]", "[0, 3.0e-3]"), "loguniform needs low > 0"),
    (("{choice: [100, 5000]}", "{choice: []}"), "choice must be a non-empty list"),
    (("n_timesteps: 400", "n_timesteps: 100"), "n_timesteps 100 is below one evaluation \\(eval_freq 200\\)"),
    (("{choice: [100, 5000]}", "{normal: [100, 200]}"), "must be one of {loguniform"),
    (("  - env: sb3_vic/Hopper-FixedGain-v0", "  - env: sb3_vic/Hopper-FixedGain-v0\n  - env: Hopper-FixedGain-v0"),
     "two arms on sb3_vic/Hopper-FixedGain-v0"),
    (("trials: 2", "trials: 2\nseeds: [0, 1]"),
     r"seeds \[0, 1\] asks for seeds trained in one process, which only td3 on sbx"),
    (("trials: 2", "trials: 2\nseeds: [0, 0]"), "seeds must be a non-empty list of distinct non-negative integers"),
    (("trials: 2", "trials: 2\nstartup_trials: -1"), "startup_trials must be an integer >= 0, got -1"),
    (("trials: 2", "trials: 2\nbackend: jax"), "backend must be one of sb3, sbx, got 'jax'"),
])
def test_a_bad_search_is_refused_in_one_line_before_ray_starts(tmp_path, capsys, change, match):
    path = write(tmp_path, CONFIG.format(out=tmp_path / "out").replace(*change))
    with pytest.raises(ConfigError, match=match):
        load_tune_config(path)
    with pytest.raises(SystemExit) as stop:
        main([str(path)])
    assert str(stop.value).startswith("sb3_vic.tune: error: ") and "\n" not in str(stop.value)
    assert not (tmp_path / "out").exists()  # nothing started


@pytest.mark.slow
def test_tuning_two_arms_on_an_equal_budget_writes_entries_train_reads_resumes_and_refuses_a_changed_search(
        tmp_path, capsys):
    out = tmp_path / "out"
    first = "  - env: sb3_vic/Hopper-FixedGain-v0"
    two_arms = CONFIG.format(out=out).replace(first, f"{first}\n  - env: sb3_vic/Hopper-VariableGain-v0")
    path = write(tmp_path, two_arms)
    main([str(path), "--workers", "2"])  # the command line
    tuned_path = out / "tuned.yml"
    assert capsys.readouterr().out.strip().endswith(f"wrote {tuned_path}; the evidence is {out / 'tuning.md'}")
    tuned = yaml.safe_load(tuned_path.read_text())
    record = yaml.safe_load((out / "tuning.yml").read_text())
    for env_id in ("sb3_vic/Hopper-FixedGain-v0", "sb3_vic/Hopper-VariableGain-v0"):
        name, entry, packaged_values = env_id.split("/")[1], tuned[env_id], zoo_entry("td3", env_id)[0]
        trials = record["results"][name]
        # the equal budget: each arm gets the same number of trials, none past n_timesteps
        assert len(trials) == 2 and all(t["env_steps"] in (200, 400) for t in trials)
        finished = [t for t in trials if t["env_steps"] == 400]
        best = max(finished, key=lambda t: t["score"])
        assert trials[0]["trial"] == best["trial"]  # best first: the top score
        assert entry["learning_rate"] == best["params"]["learning_rate"]
        assert entry["policy_kwargs"] == f"dict(net_arch={best['params']['net_arch']})"
        assert entry["learning_starts"] == best["params"]["learning_starts"]
        # only the searched values change: the rest is the packaged entry, read now
        unsearched = {k: v for k, v in packaged_values.items() if k not in ("learning_rate", "policy_kwargs",
                                                                             "learning_starts")}
        assert {k: entry[k] for k in unsearched} == unsearched
        for t in trials:  # every trial is an ordinary run folder with its evaluations
            assert (out / name / t["trial"] / "evaluations.npz").is_file()
        (packaged,) = [t for t in trials if t["packaged"]]  # the search starts from the packaged entry's values
        net_arch = parse_value(packaged_values["policy_kwargs"])["net_arch"]
        assert packaged["params"] == {"learning_rate": packaged_values["learning_rate"], "net_arch": str(net_arch),
                                      "learning_starts": packaged_values["learning_starts"]}
    assert "| env steps | last score |" in (out / "tuning.md").read_text()
    assert "(packaged)" in (out / "tuning.md").read_text()
    config = run_config("td3", "sb3_vic/Hopper-FixedGain-v0", 0, tuned_path)  # what sb3_vic.train --conf-file reads
    assert config["hyperparams"]["learning_rate"] == tuned["sb3_vic/Hopper-FixedGain-v0"]["learning_rate"]

    before = {f: f.stat().st_mtime_ns for f in out.rglob("*")}
    tuning = load_tune_config(path)
    assert run_tuning(tuning) == tuned_path  # resume: both arms are tuned, nothing runs
    assert {f: f.stat().st_mtime_ns for f in out.rglob("*")} == before  # no new trial, nothing rewritten
    changed = load_tune_config(write(tmp_path, two_arms.replace("trials: 2", "trials: 3")))
    with pytest.raises(ConfigError, match="holds a tuning with another search"):
        run_tuning(changed)


@pytest.mark.slow
def test_a_tuning_stopped_part_way_through_an_arm_resumes_at_the_trial(tmp_path, capsys):
    """Ctrl-C once the last of three trials has started (one at a time, so the others have ended): no tuned entry,
    exit 130, two of three ended (the interrupted one is not); with only what git keeps of it (a later checkout's),
    the same command keeps the first trial as it was and starts the last again."""
    out = tmp_path / "out"
    arm = out / "Hopper-FixedGain-v0"
    path = write(tmp_path, CONFIG.format(out=out).replace("trials: 2", "trials: 3").replace(
        "n_timesteps: 400", "n_timesteps: 1200"))

    def trial_folders() -> list[Path]:
        return sorted((d for d in arm.glob("*") if d.is_dir() and d.name != "tune"), key=lambda d: d.stat().st_ctime)

    def interrupt_once_the_last_trial_starts() -> None:
        deadline = time.monotonic() + 600
        while len(trial_folders()) < 3 and time.monotonic() < deadline:
            time.sleep(0.05)
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt_once_the_last_trial_starts, daemon=True).start()
    with pytest.raises(SystemExit) as stop:
        main([str(path), "--workers", "1"])
    assert stop.value.code == 130
    assert ("stopped: 2 of Hopper-FixedGain-v0's 3 trials ended; the same command resumes its search"
            in capsys.readouterr().err)
    assert not (out / "tuned.yml").exists()
    first = trial_folders()[0]  # before the deletions below, which change the folders' ctimes
    # resume from a clone of its commit: drop what the repository's .gitignore would leave out of the out folder
    in_repo = {file: Path("sweeps/tuning") / file.relative_to(out) for file in out.rglob("*") if file.is_file()}
    ignored = subprocess.run(["git", "check-ignore", "--no-index", "--stdin"], cwd=REPO, capture_output=True,
                             text=True, input="\n".join(map(str, in_repo.values()))).stdout.splitlines()
    assert any(name.endswith(".zip") for name in ignored)  # git answered: the models stay out
    for file, name in in_repo.items():
        if str(name) in ignored:
            file.unlink()
    finished = first / "evaluations.npz"
    assert np.load(finished)["timesteps"][-1] == 1200
    written = finished.stat().st_mtime_ns

    main([str(path), "--workers", "1"])
    assert "resuming Hopper-FixedGain-v0's search" in capsys.readouterr().out
    trials = yaml.safe_load((out / "tuning.yml").read_text())["results"]["Hopper-FixedGain-v0"]
    assert len(trials) == 3 and first.name in [t["trial"] for t in trials]
    assert finished.stat().st_mtime_ns == written  # the finished trial was kept, not trained again
    for t in trials:  # the restarted one too: a whole run folder, to the steps its record says
        assert np.load(arm / t["trial"] / "evaluations.npz")["timesteps"][-1] == t["env_steps"] > 0
    assert (out / "tuned.yml").exists()


@pytest.mark.slow
def test_a_failed_trial_is_recorded_the_best_comes_from_the_others_and_an_arm_that_only_fails_is_an_error(
        tmp_path):
    """A net of -1 units cannot be built (torch refuses a negative size): Optuna's seeded search (seed 0) draws
    it for the third trial, which fails; the packaged point and the second trial finish."""
    out = tmp_path / "out"
    text = CONFIG.format(out=out).replace("trials: 2", "trials: 3").replace(
        "{choice: [[16, 16], [64, 64], [128, 128]]}", "{choice: [[128, 128], [-1]]}").replace(
        "  learning_starts: {choice: [100, 5000]}\n", "")
    tuning = load_tune_config(write(tmp_path, text))
    tuned = yaml.safe_load(run_tuning(tuning).read_text())
    trials = yaml.safe_load((out / "tuning.yml").read_text())["results"]["Hopper-FixedGain-v0"]
    failed = [t for t in trials if t["score"] != t["score"]]  # NaN: no score
    assert len(trials) == 3 and len(failed) == 1
    assert failed[0]["params"]["net_arch"] == "[-1]" and failed[0]["env_steps"] == 0 and failed[0]["error"]
    assert trials[-1]["trial"] == failed[0]["trial"]  # ranked last
    assert tuned["sb3_vic/Hopper-FixedGain-v0"]["policy_kwargs"] == "dict(net_arch=[128, 128])"  # from a finished one
    assert "| [-1] | 0 | failed |" in (out / "tuning.md").read_text()

    only_failing = text.replace("[[128, 128], [-1]]", "[[-1], [-2]]").replace(str(out), str(tmp_path / "out2"))
    with pytest.raises(SystemExit) as stop:
        main([str(write(tmp_path, only_failing)), "--workers", "2"])
    assert str(stop.value).startswith("sb3_vic.tune: error: every trial of Hopper-FixedGain-v0 failed: see ")
    assert "\n" not in str(stop.value)


@pytest.mark.slow
def test_a_trial_scored_on_two_seeds_trains_both_in_lockstep_and_reports_their_mean(tmp_path, monkeypatch):
    """Also: a conf_file's entry is where the search starts and what the tuned entry completes."""
    out, study = tmp_path / "out", REPO / "sweeps" / "paper" / "hopper_study_zoo.yml"
    monkeypatch.chdir(REPO)  # the conf_file relative to the current directory, as the committed tunings give it
    text = CONFIG.format(out=out).replace("trials: 2", "trials: 2\nseeds: [0, 1]\nbackend: sbx\nstartup_trials: 1"
                                          "\nconf_file: sweeps/paper/hopper_study_zoo.yml")
    tuning = load_tune_config(write(tmp_path, text))
    tuned = yaml.safe_load(run_tuning(tuning).read_text())["sb3_vic/Hopper-FixedGain-v0"]
    study_entry = yaml.safe_load(study.read_text())["sb3_vic/Hopper-FixedGain-v0"]
    assert tuned["n_timesteps"] == study_entry["n_timesteps"] == 150000 and tuned["train_freq"] == 4
    trials = yaml.safe_load((out / "tuning.yml").read_text())["results"]["Hopper-FixedGain-v0"]
    (start,) = [t for t in trials if t["packaged"]]
    assert start["params"]["learning_rate"] == study_entry["learning_rate"]
    finished = [t for t in trials if t["env_steps"] == 400]
    assert finished  # ASHA keeps the best trial to the end
    for t in finished:
        finals = [np.load(out / "Hopper-FixedGain-v0" / t["trial"] / f"seed={s}" / "evaluations.npz")["results"][-1]
                  for s in (0, 1)]
        assert t["score"] == pytest.approx(np.mean([f.mean() for f in finals]))  # the mean over both seeds
    header = (out / "tuning.md").read_text().splitlines()[0]
    assert "td3 (sbx), 2 trials per arm (the first 1 random)" in header
    assert "scored on seeds 0, 1 (their mean)" in header


def test_a_tuning_recorded_before_seeds_and_startup_trials_existed_still_resumes(tmp_path):
    """sweeps/tuning/hopper ran before the search recorded its seeds, backend and start-up trials: their defaults
    are what it ran, so the same config resumes it (nothing runs) rather than refusing it as changed."""
    out = tmp_path / "hopper"
    shutil.copytree(REPO / "sweeps" / "tuning" / "hopper", out,
                    ignore=shutil.ignore_patterns("Hopper-*"))  # the records, without the trials' run folders
    path = write(tmp_path, (REPO / "sweeps" / "paper" / "tune_hopper.yml").read_text().replace(
        "out: sweeps/tuning/hopper", f"out: {out}"))
    assert run_tuning(load_tune_config(path)) == out / "tuned.yml"


def test_the_search_starts_from_the_entry_only_where_it_can_draw_its_values():
    from sb3_vic.tune import entry_point

    search = yaml.safe_load(CONFIG.format(out="x"))["search"]
    entry = {"learning_rate": 1e-3, "learning_starts": 5000, "policy_kwargs": "dict(net_arch=[64, 64])"}
    assert entry_point(entry, search) == ({"learning_rate": 1e-3, "net_arch": "[64, 64]", "learning_starts": 5000}, [])
    point, outside = entry_point({**entry, "learning_rate": 0.01, "learning_starts": 1000}, search)
    assert point is None
    assert outside == ["learning_rate 0.01 (loguniform [0.0001, 0.003])", "learning_starts 1000 (choice [100, 5000])"]
