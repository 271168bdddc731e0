"""sb3_vic.tune: per-arm Ray Tune + Optuna + ASHA searches with an equal budget, written as zoo entries."""

import pytest
import yaml

from sb3_vic.config import ConfigError
from sb3_vic.training import run_config
from sb3_vic.tune import load_tune_config, main, run_tuning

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
  net_arch: {{choice: [[16, 16], [64, 64]]}}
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
])
def test_a_bad_search_is_refused_in_one_line_before_ray_starts(tmp_path, capsys, change, match):
    path = write(tmp_path, CONFIG.format(out=tmp_path / "out").replace(*change))
    with pytest.raises(ConfigError, match=match):
        load_tune_config(path)
    with pytest.raises(SystemExit) as stop:
        main([str(path)])
    assert str(stop.value).startswith("sb3_vic.tune: error: ") and "\n" not in str(stop.value)
    assert not (tmp_path / "out").exists()  # nothing started


def test_tuning_writes_zoo_entries_that_train_reads_resumes_and_refuses_a_changed_search(tmp_path):
    out = tmp_path / "out"
    tuning = load_tune_config(write(tmp_path, CONFIG.format(out=out)))
    tuned_path = run_tuning(tuning, workers=2)
    tuned = yaml.safe_load(tuned_path.read_text())
    entry = tuned["sb3_vic/Hopper-FixedGain-v0"]
    record = yaml.safe_load((out / "tuning.yml").read_text())
    trials = record["results"]["Hopper-FixedGain-v0"]
    assert len(trials) == 2 and all(t["env_steps"] in (200, 400) for t in trials)
    best = trials[0]
    assert best["env_steps"] == 400 and entry["learning_rate"] == best["params"]["learning_rate"]
    assert entry["policy_kwargs"] == f"dict(net_arch={best['params']['net_arch']})"
    assert entry["learning_starts"] == best["params"]["learning_starts"]
    assert entry["n_timesteps"] == 60000  # the packaged budget; only the searched values change
    for t in trials:  # every trial is an ordinary run folder with its evaluations
        assert (out / "Hopper-FixedGain-v0" / t["trial"] / "evaluations.npz").is_file()
    assert "| env steps | last score |" in (out / "tuning.md").read_text()
    (packaged,) = [t for t in trials if t["packaged"]]  # the search starts from the packaged entry's values
    assert packaged["params"] == {"learning_rate": 1e-3, "net_arch": "[64, 64]", "learning_starts": 5000}
    assert "(packaged)" in (out / "tuning.md").read_text()
    config = run_config("td3", "sb3_vic/Hopper-FixedGain-v0", 0, tuned_path)  # what sb3_vic.train --conf-file reads
    assert config["hyperparams"]["learning_rate"] == best["params"]["learning_rate"]

    assert run_tuning(tuning) == tuned_path  # resume: the arm is tuned, nothing runs
    changed = load_tune_config(write(tmp_path, CONFIG.format(out=out).replace("trials: 2", "trials: 3")))
    with pytest.raises(ConfigError, match="holds a tuning with another search"):
        run_tuning(changed)
