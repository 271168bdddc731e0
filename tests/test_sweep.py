"""Sweeps on local Ray (tiny), resume, crash handling, and the report's statistics on fixture data."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from sb3_vic import statistics
from sb3_vic.envs import HopperEnv
from sb3_vic.evaluation import episode_metrics, load_episode
from sb3_vic.report import curve_band, interval_estimates, iqm, late_rise, report
from sb3_vic.sweep import FINAL_EPISODE, check_unchanged, expand, load_sweep, run_sweep, trial_config

pytest.importorskip("ray")

TINY_ARM = {"hyperparams": {"learning_starts": 100, "batch_size": 32}}


def sweep_config(tmp_path, kp_values):
    return {"out": str(tmp_path / "sweep"), "algo": "td3", "n_timesteps": 300, "seeds": [0], "eval_freq": 150,
            "eval_episodes": 1,
            "arms": [{"env": "sb3_vic/Hopper-FixedGain-v0", "env_kwargs": {"kp": kp_values, "episode_duration": 0.5},
                      **TINY_ARM}]}


def test_grid_expansion():
    sweep = {"algo": ["td3", "ddpg"], "seeds": [0, 1, 2], "arms": [
        {"env": "sb3_vic/Hopper-Torque-v0"},
        {"env": "sb3_vic/Hopper-FixedGain-v0", "env_kwargs": {"kp": [1.0, 5.0]}, "seeds": [7]}]}
    trials = expand(sweep)
    assert len(trials) == 2 * (3 + 2)
    assert {t.arm for t in trials} == {"td3 Hopper-Torque-v0", "ddpg Hopper-Torque-v0",
                                       "td3 Hopper-FixedGain-v0 kp=1.0",
                                       "td3 Hopper-FixedGain-v0 kp=5.0", "ddpg Hopper-FixedGain-v0 kp=1.0",
                                       "ddpg Hopper-FixedGain-v0 kp=5.0"}
    assert len({t.name for t in trials}) == len(trials)
    assert [(t.algo, t.seed) for t in trials[:3]] == [("td3", 0), ("td3", 1), ("td3", 2)]  # the listed order


def test_an_arm_with_its_own_algo_runs_with_that_one_only_in_the_listed_order():
    sweep = {"algo": ["td3", "sac"], "seeds": [0], "arms": [
        {"env": "sb3_vic/Hopper-VariableGain-v0", "algo": "ddpg"},
        {"env": "sb3_vic/Hopper-FixedGain-v0"},
        {"env": "sb3_vic/Hopper-Torque-v0", "algo": ["ddpg", "td3"]}]}
    assert [t.arm for t in expand(sweep)] == [
        "ddpg Hopper-VariableGain-v0", "td3 Hopper-FixedGain-v0", "ddpg Hopper-Torque-v0", "td3 Hopper-Torque-v0",
        "sac Hopper-FixedGain-v0"]


def test_an_arm_listed_once_per_seed_runs_seed_by_seed_as_one_arm():
    sweep = {"seeds": [0], "arms": [{"env": f"sb3_vic/Hopper-{control}-v0", "seeds": [seed]}
                                    for seed in (0, 1) for control in ("VariableGain", "FixedGain")]}
    trials = expand(sweep)
    assert [(t.seed, t.arm) for t in trials] == [(0, "td3 Hopper-VariableGain-v0"), (0, "td3 Hopper-FixedGain-v0"),
                                                 (1, "td3 Hopper-VariableGain-v0"), (1, "td3 Hopper-FixedGain-v0")]


def test_a_sequence_kwarg_is_one_word_of_the_arm_and_its_folder():
    """A per-joint gain vector, e.g. the arm's fixed Kp, names its arm without spaces."""
    (trial,) = expand({"seeds": [0], "arms": [{"env": "sb3_vic/KukaCircleHeight-FixedGain-v0",
                                               "env_kwargs": {"kp": [[30.0, 30.0, 15.0, 15.0, 5.0, 3.0, 1.0]]}}]})
    assert trial.env_kwargs["kp"] == [30.0, 30.0, 15.0, 15.0, 5.0, 3.0, 1.0]
    assert trial.arm == "td3 KukaCircleHeight-FixedGain-v0 kp=[30.0,30.0,15.0,15.0,5.0,3.0,1.0]"
    assert trial.name == "td3__KukaCircleHeight-FixedGain-v0__kp=[30.0,30.0,15.0,15.0,5.0,3.0,1.0]__seed=0"


def test_a_per_seed_kwarg_follows_the_seed_within_one_arm(tmp_path):
    """The paper's arm trainings: each seed draws another circle, and the six make one arm."""
    sweep = {"seeds": [0, 1, 2, 3, 4, 5, 6], "arms": [
        {"env": "sb3_vic/KukaCircleHeight-VariableGain-v0",
         "env_kwargs": {"circle": {"per_seed": [0, 1, 2, 3, 4, 5]}, "target_span": [0.1, 0.2]}}]}
    trials = expand(sweep)
    assert len(trials) == 2 * 7 and {t.env_kwargs["circle"] for t in trials} == set(range(6))
    assert all(t.env_kwargs["circle"] == t.seed % 6 for t in trials)
    assert {t.arm for t in trials} == {"td3 KukaCircleHeight-VariableGain-v0 circle=per_seed target_span=0.1",
                                       "td3 KukaCircleHeight-VariableGain-v0 circle=per_seed target_span=0.2"}
    assert len({t.name for t in trials}) == len(trials)
    path = tmp_path / "s.yml"
    path.write_text("out: x\nn_timesteps: 100\nseeds: [0]\n"
                    "arms: [{env: sb3_vic/KukaCircle-Torque-v0, env_kwargs: {circle: {per_seed: []}}}]\n")
    with pytest.raises(ValueError, match="env_kwargs circle: per_seed takes a non-empty list of values"):
        load_sweep(path)


def test_the_sweeps_backend_reaches_every_trial():
    sweep = {"n_timesteps": 100, "seeds": [0, 1], "arms": [{"env": "sb3_vic/Hopper-Torque-v0"}]}
    assert [trial_config(t, sweep)["backend"] for t in expand(sweep)] == ["sb3", "sb3"]
    try:
        import sbx  # noqa: F401
    except ImportError:
        with pytest.raises(ValueError, match="--backend sbx needs SBX and JAX"):
            trial_config(expand(sweep)[0], {**sweep, "backend": "sbx"})
    else:
        assert [trial_config(t, {**sweep, "backend": "sbx"})["backend"] for t in expand(sweep)] == ["sbx", "sbx"]


@pytest.mark.slow
def test_tiny_sweep_completes_and_resume_skips_finished_trials(tmp_path):
    sweep = sweep_config(tmp_path, [3.0, 5.0])
    counts = run_sweep(sweep, max_workers=2)
    assert counts == {"total": 2, "skipped": 0, "done": 2, "failed": 0, "not_started": 0}
    results = sorted((tmp_path / "sweep" / "trials").glob("*/result.json"))
    assert len(results) == 2
    before = [r.read_text() for r in results]
    for r in results:
        record = json.loads(r.read_text())
        assert record["status"] == "done" and (r.parent / record["run_dir"] / "final_model.zip").exists()
        # the final measurement's first episode, step by step, gives back its metrics without the model
        episode = load_episode(r.parent / record["run_dir"] / FINAL_EPISODE, HopperEnv)
        assert episode_metrics(episode)["return"] == pytest.approx(record["final_metrics"]["return"])
        assert list(record["robustness"]) == list(HopperEnv.robustness({}))  # the grounds at -5, 0 and +5 cm
        assert all(0.0 <= m["solved"] <= 1.0 for m in record["robustness"].values())
    out = report(tmp_path / "sweep")  # the robot's figures of each arm's best trial, and the robustness table
    assert {p.name for p in (out / "best_episodes").rglob("*.png")} == {"impedance_profile.png", "comparison.png"}
    assert len(list((out / "best_episodes").glob("*/impedance_profile.png"))) == 2  # one folder per arm
    assert "| ground -5 cm | ground +0 cm | ground +5 cm |" in (out / "report.md").read_text()
    shutil.rmtree(out)
    counts = run_sweep(sweep, max_workers=2)  # resume: nothing left to do
    assert counts["skipped"] == 2 and counts["done"] == 0
    assert [r.read_text() for r in results] == before  # never overwritten
    assert not list((tmp_path / "sweep" / "trials").glob("*/attempt_2"))


@pytest.mark.slow
def test_resume_with_another_config_is_refused_and_changes_nothing(tmp_path):
    """A trial's folder holds only its arm and seed: a changed budget must not reuse old results."""
    sweep = sweep_config(tmp_path, [5.0])
    assert run_sweep(sweep, max_workers=1)["done"] == 1
    before = {p: p.read_bytes() for p in (tmp_path / "sweep").rglob("*") if p.is_file()}
    longer = {**sweep, "n_timesteps": 600}
    with pytest.raises(ValueError, match="hyperparams.n_timesteps: 300 then, 600 now"):
        run_sweep(longer, max_workers=1)
    assert {p: p.read_bytes() for p in (tmp_path / "sweep").rglob("*") if p.is_file()} == before
    grown = {**sweep, "seeds": [0, 1]}  # more seeds of the same config: the finished one is kept
    assert run_sweep(grown, max_workers=1) == {"total": 2, "skipped": 1, "done": 1, "failed": 0, "not_started": 0}


def test_a_resumed_trial_must_match_the_env_it_ran_with(tmp_path):
    """The env as it ran (recorded defaults, given kwargs on top) must match: a kwarg the package added since
    (here ``observe_filter``) at its default, or a default changed since that the sweep sets, changes nothing."""
    sweep = sweep_config(tmp_path, [5.0])
    assert run_sweep(sweep, max_workers=1)["done"] == 1
    (trial,) = expand(sweep)
    folder = tmp_path / "sweep" / "trials" / trial.name
    config_file = folder / json.loads((folder / "result.json").read_text())["run_dir"] / "config.yml"
    recorded = yaml.safe_load(config_file.read_text())
    assert recorded["env_kwargs"]["kp"] == 5.0

    def check(**defaults_then):
        config_file.write_text(yaml.safe_dump({**recorded, "env_defaults": defaults_then}))
        check_unchanged(folder, trial_config(trial, sweep))

    defaults = recorded["env_defaults"]
    check(**{k: v for k, v in defaults.items() if k != "observe_filter"})  # recorded before the kwarg existed
    with pytest.raises(ValueError, match="env.observe_filter: True then, False now"):
        check(**{**defaults, "observe_filter": True})
    check(**{**defaults, "kp": 3.0})  # the package's default then; the sweep gave 5 then and now
    with pytest.raises(ValueError, match="env.decimation: 8 then, 16 now"):
        check(**{**defaults, "decimation": 8})  # a default the sweep does not set: the env differed


@pytest.mark.parametrize("name", ["hopper_reduced", "kuka_height_reduced"])
def test_the_committed_sweeps_still_match_their_configs(name):
    """So their commands resume them (runs saved before configs named their backend too; hopper_reduced pins the
    packaged entries it ran with)."""
    root = Path(__file__).resolve().parents[1]
    sweep = load_sweep(root / "sweeps" / "pilots" / f"{name}.yml")
    folder = root / sweep["out"] / "trials"
    finished = [t for t in expand(sweep) if (folder / t.name / "result.json").exists()]
    assert len(finished) == len(expand(sweep))
    for trial in finished:
        check_unchanged(folder / trial.name, trial_config(trial, sweep))


@pytest.mark.slow
def test_a_crashing_trial_is_recorded_retried_once_and_the_others_finish(tmp_path):
    counts = run_sweep(sweep_config(tmp_path, [-1.0, 5.0]), max_workers=2)
    assert counts["done"] == 1 and counts["failed"] == 1
    failures = [json.loads(line) for line in (tmp_path / "sweep" / "failures.jsonl").read_text().splitlines()]
    assert [f["attempt"] for f in failures] == [1, 2]
    assert all("kp must be finite and > 0" in f["error"] for f in failures)
    crashed = tmp_path / "sweep" / "trials" / failures[0]["trial"]
    assert (crashed / "attempt_1" / "error.txt").exists() and not (crashed / "result.json").exists()


@pytest.mark.parametrize("cpus", [0.0, 3.0])
def test_cpus_per_trial_that_cannot_be_scheduled_are_refused(tmp_path, cpus):
    """0 ran every trial at once; more than the local Ray has left the sweep waiting forever."""
    with pytest.raises(ValueError, match=f"cpus per trial must be > 0 and at most the local Ray's 2 CPUs, got {cpus}"):
        run_sweep(sweep_config(tmp_path, [5.0]), cpus_per_trial=cpus, max_workers=2)
    assert not (tmp_path / "sweep").exists()


def test_load_sweep_names_what_is_missing(tmp_path):
    path = tmp_path / "s.yml"
    path.write_text("out: x\nseeds: [0]\narms: []\n")
    with pytest.raises(ValueError, match="lacks 'n_timesteps'"):
        load_sweep(path)


@pytest.mark.parametrize("extra, match", [
    ("seeds: [0, a]", "seeds must be a non-empty list of integers, got \\[0, 'a'\\]"),
    ("seeds: []", "seeds must be a non-empty list of integers"),
    ("seeds: [0]\neval_episodes: 0", "eval_episodes must be an integer >= 1, got 0"),
    ("seeds: [0]\neval_freq: 1.5", "eval_freq must be an integer >= -1, got 1.5"),
    ("seeds: [0]\nbackend: jax", "backend must be one of sb3, sbx, got 'jax'"),
])
def test_load_sweep_names_a_malformed_entry(tmp_path, extra, match):
    path = tmp_path / "s.yml"
    path.write_text(f"out: x\nn_timesteps: 100\narms: [{{env: sb3_vic/Hopper-Torque-v0}}]\n{extra}\n")
    with pytest.raises(ValueError, match=match):
        load_sweep(path)


def test_a_sweep_that_would_pool_two_setups_under_one_label_is_refused(tmp_path):
    """Per-arm hyperparams are not in an arm's label: two arms of one label that differ in them would be
    reported as one arm (issue 45: learners and filters must not mix inside a cell)."""
    path = tmp_path / "s.yml"
    path.write_text("out: x\nn_timesteps: 100\nseeds: [0]\narms:\n"
                    "  - {env: sb3_vic/Hopper-VariableGain-v0}\n"
                    "  - {env: sb3_vic/Hopper-VariableGain-v0, seeds: [1], hyperparams: {noise_std: 0.3}}\n")
    with pytest.raises(ValueError, match=r"arm 'td3 Hopper-VariableGain-v0' is listed with hyperparams \{\} and "
                                         r"\{'noise_std': 0.3\}, and the report would pool them"):
        load_sweep(path)
    path.write_text(path.read_text().replace("seeds: [1], hyperparams", "env_kwargs: {action_filter: 1.0}, "
                                             "seeds: [1], hyperparams"))
    assert len(load_sweep(path)["arms"]) == 2  # told apart by the filter: two labels, two arms


def test_every_committed_sweep_and_tune_config_loads_and_resolves_each_arms_entry(monkeypatch):
    """The studies' files are the package's record: a code change that makes one unreadable, or one of its arms
    lose its zoo entry or id, fails here rather than at the next sitting's resume."""
    from sb3_vic.config import load_yaml
    from sb3_vic.tune import load_tune_config

    root = Path(__file__).resolve().parents[1]
    monkeypatch.chdir(root)  # conf_file paths are relative to the repository
    checked = 0
    for path in sorted((root / "sweeps").glob("*/*.yml")):
        config = load_yaml(path)
        if not isinstance(config, dict) or "arms" not in config:
            continue  # a zoo config
        if "search" in config:
            load_tune_config(path)
        else:
            sweep = load_sweep(path)
            for trial in {(t.algo, t.env_id, json.dumps(t.hyperparams)): t for t in expand(sweep)}.values():
                trial_config(trial, sweep)
        checked += 1
    assert checked >= 40


def fixture_sweep(tmp_path, finals_by_arm):
    """A sweep folder written by hand: each trial's evaluations end at its final score."""
    root = tmp_path / "fixture"
    (root / "trials").mkdir(parents=True)
    (root / "sweep.yml").write_text(yaml.safe_dump({"solved_threshold": 3.0}))
    for arm, finals in finals_by_arm.items():
        for seed, final in enumerate(finals):
            trial = root / "trials" / f"{arm}__seed={seed}"
            (trial / "attempt_1").mkdir(parents=True)
            results = np.array([[0.0, 0.0], [final / 2, final / 2], [final - 1, final + 1]])  # 2 episodes each
            np.savez(trial / "attempt_1" / "evaluations.npz", timesteps=[100, 200, 300], results=results,
                     ep_lengths=np.ones_like(results))
            (trial / "result.json").write_text(json.dumps({"trial": trial.name, "arm": arm, "seed": seed,
                                                           "status": "done", "run_dir": "attempt_1"}))
    return root


def test_report_numbers_match_a_hand_computation(tmp_path):
    root = fixture_sweep(tmp_path, {"A": [1.0, 2.0, 3.0, 10.0], "B": [5.0, 5.0, 5.0]})
    out = report(root)
    stats = json.loads((out / "stats.json").read_text())
    rows = {r["arm"]: r for r in stats["arms"]}
    assert rows["A"]["mean"] == pytest.approx(4.0)  # (1 + 2 + 3 + 10) / 4
    assert rows["A"]["iqm"] == pytest.approx(2.5)  # mean of the middle two: (2 + 3) / 2
    assert rows["A"]["solved"] == pytest.approx(0.5)  # 3 and 10 reach the threshold 3
    assert rows["B"] == {**rows["B"], "n": 3, "mean": 5.0, "iqm": 5.0, "mean_ci": [5.0, 5.0], "solved": 1.0}
    low, high = rows["A"]["mean_ci"]
    assert 1.0 <= low < 4.0 < high <= 10.0
    text = (out / "report.md").read_text()
    assert "| A | 4 | 4.0 [" in text and "| 50% |" in text
    assert "| B | 3 | 5.0 [5.0, 5.0] | 5.0 [5.0, 5.0] | 100% | – | – |" in text  # 3 evaluations: no late rise
    assert rows["B"]["late_rise"] is None and rows["B"]["late_rise_fraction"] is None
    for name in ("final_scores.png", "learning_curves.png", "best_runs.png", "performance_profiles.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    (pair,) = stats["improvement_probabilities"]  # P(A > B): 10 beats each 5, 1-3 lose to each: 3 of 12 pairs
    assert pair["x"] == "A" and pair["y"] == "B" and pair["probability"] == pytest.approx(0.25)
    assert 0.0 <= pair["ci"][0] <= 0.25 <= pair["ci"][1] <= 1.0
    assert "| A | B | 0.25 [" in text


def test_report_takes_the_median_of_each_robot_metric_and_never_prints_nan(tmp_path):
    """A trial without landings has a NaN landing ratio: an arm of them reads "–", and the others' median skips it."""
    root = fixture_sweep(tmp_path, {"hops": [1.0, 2.0, 3.0], "stands": [0.0, 0.0]})
    for trial, ratio in (("hops__seed=0", 0.8), ("hops__seed=1", float("nan")), ("hops__seed=2", 1.4),
                         ("stands__seed=0", float("nan")), ("stands__seed=1", float("nan"))):
        record = json.loads((root / "trials" / trial / "result.json").read_text())
        record["final_metrics"] = {"return": 1.0, "term/height": 1.0, "landing_ratio": ratio, "solved": 0.0}
        (root / "trials" / trial / "result.json").write_text(json.dumps(record))
    out = report(root)
    rows = {r["arm"]: r for r in json.loads((out / "stats.json").read_text())["arms"]}
    assert rows["hops"]["metrics"] == {"landing_ratio": pytest.approx(1.1)} and rows["stands"]["metrics"] == {
        "landing_ratio": None}
    text = (out / "report.md").read_text()
    assert "| hops | 1.1 |" in text and "| stands | – |" in text and "nan" not in text.lower()


def test_report_counts_the_trials_that_ever_solved_and_the_median_step_of_their_first_solve(tmp_path):
    """How fast an arm learns: the first evaluation meeting the robot's criteria (``eval_metrics/solved`` in
    progress.csv); a trial that never solved counts as never, and an arm without metrics reads "–"."""
    root = fixture_sweep(tmp_path, {"fast": [1.0, 2.0, 3.0], "slow": [1.0, 2.0, 3.0], "old": [1.0]})
    solved = {"fast": [[0, 1, 1], [0, 0, 1], [0, 0, 0]], "slow": [[0, 0, 1], [0, 0, 0], [0, 0, 0]]}
    for arm, trials in solved.items():
        for seed, flags in enumerate(trials):
            rows = "".join(f"{step},{flag}\n" for step, flag in zip([100, 200, 300], flags))
            (root / "trials" / f"{arm}__seed={seed}" / "attempt_1" / "progress.csv").write_text(
                "time/total_timesteps,eval_metrics/solved\n" + rows)
    out = report(root)
    rows = {r["arm"]: r for r in json.loads((out / "stats.json").read_text())["arms"]}
    assert (rows["fast"]["first_solved_trials"], rows["fast"]["first_solved_median"]) == (2, 300.0)
    assert (rows["slow"]["first_solved_trials"], rows["slow"]["first_solved_median"]) == (1, None)
    assert (rows["old"]["first_solved_trials"], rows["old"]["first_solved_median"]) == (None, None)
    text = (out / "report.md").read_text()
    scores_table = text.split("\n\n")[1]  # the first table: one row per arm, the new column last
    last_cells = {line.split("|")[1].strip(): line.rsplit("|", 2)[-2].strip()
                  for line in scores_table.splitlines()[2:]}
    assert last_cells == {"fast": "2/3 · 0.3k", "slow": "1/3 · never", "old": "–"}


def test_report_refuses_trials_of_one_arm_evaluated_at_different_steps(tmp_path):
    """Their learning curves would be averaged at the wrong steps (e.g. after a change of eval_freq)."""
    root = fixture_sweep(tmp_path, {"a": [1.0, 2.0]})
    data = dict(np.load(root / "trials" / "a__seed=1" / "attempt_1" / "evaluations.npz"))
    np.savez(root / "trials" / "a__seed=1" / "attempt_1" / "evaluations.npz", **{**data, "timesteps": [50, 100, 150]})
    with pytest.raises(ValueError, match=r"arm 'a' were evaluated at different steps \(\[50, 100, 150\]\.\.\. vs"):
        report(root)


def test_late_rise_compares_the_mean_curves_last_evaluations_with_those_before():
    curves = np.array([[0.0, 90.0, 100.0, 100.0, 100.0, 100.0, 104.0, 104.0, 104.0],
                       [0.0, 110.0, 100.0, 100.0, 100.0, 100.0, 106.0, 106.0, 106.0]])
    rise, fraction = late_rise(curves)  # windows of 3: mean 100 at evaluations 3-5, 105 at 6-8
    assert rise == pytest.approx(5.0) and fraction == pytest.approx(0.05)
    assert late_rise(curves[:, :5]) == (None, None)  # too short for two windows
    assert late_rise(np.zeros((2, 6))) == (0.0, None)  # no fraction of a zero score


def test_late_rise_gives_no_fraction_of_a_score_near_zero():
    # an arm that never learns: -40 at first, then about 0; a fraction of -0.5 would read as -300 %
    curve = np.array([[-40.0, -20.0, -10.0, -0.5, -0.5, -0.5, 1.0, 1.0, 1.0]])
    rise, fraction = late_rise(curve)
    assert rise == pytest.approx(1.5) and fraction is None
    # the same rise from a score that is a real share of the curve's scale keeps its fraction
    assert late_rise(curve - 10.0)[1] == pytest.approx(1.5 / 10.5)


def test_statistics_helpers():
    assert iqm(np.array([1.0, 2.0, 3.0, 100.0, 4.0, 5.0, 6.0, 7.0])) == pytest.approx(4.5)  # mean of 3, 4, 5, 6
    estimate = statistics.interval(np.arange(20.0), "mean")
    assert estimate.low < 9.5 < estimate.high and estimate.high - estimate.low < 8
    band = curve_band(np.array([[0.0, 1.0, 2.0], [0.0, 3.0, 4.0], [0.0, 5.0, 6.0]]))
    assert band.shape == (2, 3) and band[0, 0] == band[1, 0] == 0.0 and band[0, 1] < 3.0 < band[1, 1]


def test_bootstrap_intervals_repeat_for_the_same_seed_whatever_numpys_global_rng_did():
    """A report regenerated from the same trials gives the same CIs, and the caller's global RNG is left where it
    was (rliable, behind the curves' bands, draws its resamples from np.random)."""
    scores = np.array([1385.0, 1512.0, 1358.0, 1218.0, 1507.0])
    first = statistics.interval(scores, "iqm")
    np.random.seed(123)
    expected_next = np.random.rand()
    np.random.seed(123)
    assert statistics.interval(scores, "iqm") == first
    curves = np.array([[0.0, 1.0, 2.0], [0.0, 3.0, 4.0], [0.0, 5.0, 6.0]])
    band = curve_band(curves)
    assert np.random.rand() == expected_next
    np.random.rand(7)  # the global RNG moved on: the band is drawn from its own
    assert np.array_equal(curve_band(curves), band)


def test_an_arms_bootstrap_interval_does_not_depend_on_the_other_arms():
    """Adding an arm to a sweep leaves the CIs the report gave the others."""
    scores = {"fixed": np.array([1385.0, 1512.0, 1358.0, 1218.0, 1507.0]),
              "variable": np.array([1965.0, 1836.0, 1798.0, 1775.0, 1922.0])}
    alone = interval_estimates({"variable": scores["variable"]}, "iqm")["variable"]
    assert interval_estimates(scores, "iqm")["variable"] == alone


def test_an_arm_whose_env_kwargs_the_env_refuses_stops_the_sweep_before_any_trial(tmp_path):
    """``kp_range: [0.5, 20.0]`` is a grid axis of two arms, each refused by the env: one line names the arm and
    says how to write one value that is a list, and nothing is trained."""
    from sb3_vic.config import ConfigError
    from sb3_vic.sweep import check_arms

    path = tmp_path / "sweep.yml"
    path.write_text(yaml.safe_dump({"out": str(tmp_path / "out"), "n_timesteps": 1000, "seeds": [0], "arms": [
        {"env": "sb3_vic/Hopper-VariableGain-v0", "env_kwargs": {"kp_range": [0.5, 20.0]}}]}))
    with pytest.raises(ConfigError, match=r"arm 'td3 Hopper-VariableGain-v0 kp_range=0.5': kp_range must be a pair "
                                          r".*write kp_range: \[\[\.\.\.\]\] for one value that is a list"):
        check_arms(load_sweep(path), path)
    assert not (tmp_path / "out").exists()
    path.write_text(yaml.safe_dump({"out": str(tmp_path / "out"), "n_timesteps": 1000, "seeds": [0], "arms": [
        {"env": "sb3_vic/Hopper-VariableGain-v0", "env_kwargs": {"kp_range": [[0.5, 20.0]]}}]}))
    check_arms(load_sweep(path), path)  # [[0.5, 20.0]]: one arm, which builds


def test_without_a_solved_threshold_the_report_claims_no_score_as_solved(tmp_path):
    """A new robot's sweep without solved_threshold printed "solved (score >= 0) 100 %" while its own solved
    criteria gave 0 %: now the score column says none is set and the robot's criteria stand alone."""
    root = fixture_sweep(tmp_path, {"A": [1.0, 2.0, 3.0]})
    (root / "sweep.yml").write_text(yaml.safe_dump({}))
    for trial in (root / "trials").iterdir():
        record = json.loads((trial / "result.json").read_text())
        (trial / "result.json").write_text(json.dumps({**record, "final_metrics": {"return": 1.0, "solved": 0.0}}))
    text = (report(root) / "report.md").read_text()
    assert "solved by score (no solved_threshold set)" in text and "score >= 0" not in text
    assert "| A | 3 |" in text and "| – | 0% |" in text  # no score threshold, 0 % by the robot's criteria
