"""python -m sb3_vic.evaluate on tiny trained models, and the figures written during training."""

import json

import gymnasium as gym
import numpy as np
import pytest
from PIL import Image, ImageSequence
from stable_baselines3 import TD3
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_vic.envs.hopper import MIN_FLIGHT_TIME
from sb3_vic.evaluate import main as evaluate
from sb3_vic.evaluation import episode_metrics, evaluate_model, load_episode, load_policy, save_episode
from sb3_vic.train import main as train

TINY = ["-n", "300", "--eval-freq", "150", "--eval-episodes", "1", "--no-progress",
        "--hyperparams", "learning_starts:100", "batch_size:32"]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("runs")
    train(["--algo", "td3", "--backend", "sb3", "--env", "sb3_vic/Hopper-VariableGain-v0", "-f", str(root), *TINY,
           "--env-kwargs", "episode_duration:1.0"])
    train(["--algo", "ddpg", "--backend", "sb3", "--env", "sb3_vic/Hopper-FixedGain-v0", "-f", str(root), *TINY,
           "--env-kwargs", "episode_duration:1.0"])
    train(["--algo", "td3", "--backend", "sb3", "--env", "sb3_vic/KukaCircleHeight-VariableGain-v0", "-f", str(root),
           *TINY,
           "--hyperparams", "normalize:True", "--env-kwargs", "episode_duration:1.0"])
    return {"hopper": root / "td3" / "Hopper-VariableGain-v0_1", "fixed": root / "ddpg" / "Hopper-FixedGain-v0_1",
            "arm": root / "td3" / "KukaCircleHeight-VariableGain-v0_1"}


def is_png(path):
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(path) as image:
        image.verify()
    return True


def test_hopper_files_metrics_and_video(runs, tmp_path):
    out = tmp_path / "eval"
    evaluate(["--model", str(runs["hopper"] / "final_model.zip"), "--episodes", "2", "--seed", "4", "--video",
              "--out", str(out)])
    assert is_png(out / "impedance_profile.png")
    metrics = json.loads((out / "metrics.json").read_text())["Hopper-VariableGain-v0_1"]
    assert metrics["env_id"] == "sb3_vic/Hopper-VariableGain-v0" and metrics["seeds"] == [4, 5]

    # an independent recomputation of episode 1 (seed 5) from its own rollout
    model = TD3.load(runs["hopper"] / "final_model.zip")
    env = gym.make("sb3_vic/Hopper-VariableGain-v0", episode_duration=1.0)
    obs, _ = env.reset(seed=5)
    rewards, terms, contact, heights, forces, errors = [], {}, [], [], [], []
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(model.predict(obs, deterministic=True)[0])
        errors.append(info["q_des"] - info["q"])  # this step's target against the joints after it
        rewards.append(reward)
        for k, v in info["reward_terms"].items():
            terms[k] = terms.get(k, 0.0) + v
        contact.append(info["in_contact"])
        heights.append(info["base_height"])
        forces.append(info["contact_force"])
        done = terminated or truncated
    episode = metrics["episodes"][1]
    assert episode["return"] == pytest.approx(sum(rewards))
    for k, v in terms.items():
        assert episode[f"term/{k}"] == pytest.approx(v)
    assert episode["peak_force_bw"] == pytest.approx(max(forces) / (0.667 * 9.81))
    assert episode["tracking_error"] == pytest.approx(np.sqrt(np.mean(np.square(errors))))
    flights = "".join("g" if c else "a" for c in contact).split("g")
    min_steps = MIN_FLIGHT_TIME / env.unwrapped.dt
    assert episode["hops"] == sum(1 for f in flights if len(f) >= min_steps)
    assert metrics["mean"]["return"] == pytest.approx(np.mean([e["return"] for e in metrics["episodes"]]))

    with Image.open(out / "video.gif") as gif:
        # one 20 ms frame per env step, 1 s at 62.5 Hz; Pillow merges identical frames, adding their durations
        assert sum(frame.info["duration"] for frame in ImageSequence.Iterator(gif)) == 20 * len(rewards) == 20 * 62
        assert gif.size == (320, 240)


def test_compare_puts_models_in_one_table_and_figure(runs, tmp_path, capsys):
    out = tmp_path / "cmp"
    evaluate(["--model", str(runs["hopper"] / "final_model.zip"), "--compare", str(runs["fixed"] / "final_model.zip"),
              "--episodes", "2", "--out", str(out)])
    metrics = json.loads((out / "metrics.json").read_text())
    assert set(metrics) == {"Hopper-VariableGain-v0_1", "Hopper-FixedGain-v0_1"}
    assert all(m["seeds"] == [0, 1] for m in metrics.values())
    assert is_png(out / "comparison.png") and is_png(out / "impedance_profile.png")
    printed = capsys.readouterr().out
    assert "Hopper-VariableGain-v0_1" in printed and "Hopper-FixedGain-v0_1" in printed
    assert "nan" not in printed.lower()  # a metric no episode has (a landing ratio without landings) reads "–"


def test_arm_metrics_force_figure_and_vecnormalize(runs, tmp_path):
    assert (runs["arm"] / "vecnormalize.pkl").exists()
    out = tmp_path / "arm"
    evaluate(["--model", str(runs["arm"] / "best_model.zip"), "--episodes", "1", "--out", str(out)])
    assert is_png(out / "table_force.png")
    episode = json.loads((out / "metrics.json").read_text())["KukaCircleHeight-VariableGain-v0_1"]["episodes"][0]
    assert {"circle_error", "force_error", "in_contact", "link_contact", "solved", "term/distance",
            "term/link_contact"} <= set(episode)
    assert 0.0 <= episode["in_contact"] <= 1.0 and episode["circle_error"] > 0 and episode["solved"] in (0.0, 1.0)


def test_training_writes_figures_and_histograms_to_tensorboard(runs):
    for run, image in ((runs["hopper"], "eval/impedance_profile"), (runs["arm"], "eval/table_force")):
        events = EventAccumulator(str(next(run.glob("events.out.tfevents.*"))), size_guidance={"images": 0})
        events.Reload()
        assert image in events.Tags()["images"]
        assert len(events.Images(image)) == 2  # one per evaluation
        assert {"eval/kp_0", "eval/q_des_1"} <= set(events.Tags()["histograms"])


def test_missing_model_is_a_one_line_error(tmp_path):
    with pytest.raises(SystemExit, match="no model file at"):
        evaluate(["--model", str(tmp_path / "nope.zip")])


def test_another_robot_or_control_is_refused_but_another_task_of_the_same_is_not(runs, tmp_path):
    """A torque-sized action read as targets has the right shape, so SB3 alone would run it."""
    model = str(runs["hopper"] / "final_model.zip")
    for env_id, what in (("sb3_vic/Hopper-FixedGain-v0", "is FixedGain control of the HopperEnv"),
                         ("sb3_vic/KukaCircle-VariableGain-v0", "is VariableGain control of the KukaCircleEnv")):
        with pytest.raises(SystemExit, match=f"trained on sb3_vic/Hopper-VariableGain-v0 .*{what}"):
            evaluate(["--model", model, "--env", env_id, "--episodes", "1", "--out", str(tmp_path)])
    arm = str(runs["arm"] / "best_model.zip")  # trained with a random table height, tested on the fixed one
    evaluate(["--model", arm, "--env", "sb3_vic/KukaCircle-VariableGain-v0", "--episodes", "1", "--out", str(tmp_path)])
    assert json.loads((tmp_path / "metrics.json").read_text())["KukaCircleHeight-VariableGain-v0_1"]["env_id"] == \
        "sb3_vic/KukaCircle-VariableGain-v0"


def test_another_task_takes_its_own_uncertainty_not_the_runs(runs):
    """A policy trained on random table heights, tested on the fixed table or on random frictions, gets
    that task's table, not the heights its run recorded."""
    model = runs["arm"] / "final_model.zip"
    uncertainty = ("table_height_range", "friction_range", "stiffness_range")
    for env_id, expected in (("sb3_vic/KukaCircleHeight-VariableGain-v0", ((0.8, 1.0), None, None)),
                             ("sb3_vic/KukaCircle-VariableGain-v0", (None, None, None)),
                             ("sb3_vic/KukaCircleFriction-VariableGain-v0", (None, (0.0, 1.0), None))):
        _, _, kwargs, _ = load_policy(model, env_id, {})
        assert tuple(None if kwargs[k] is None else tuple(kwargs[k]) for k in uncertainty) == expected
        assert kwargs["target_map"] == "relative" and kwargs["reward"] == "tuned"  # the policy's meaning kept
    _, _, kwargs, _ = load_policy(runs["hopper"] / "final_model.zip", "sb3_vic/Hopper-VariableGain-Tracking-v0", {})
    gym.make("sb3_vic/Hopper-VariableGain-Tracking-v0", **kwargs).close()  # the tracking id's own k


def test_compare_of_ids_with_different_terms_and_of_two_robots(runs, tmp_path, capsys):
    train(["--algo", "td3", "--backend", "sb3",
           "--env", "sb3_vic/Hopper-VariableGain-Tracking-v0", "-f", str(tmp_path), *TINY,
           "--eval-freq", "-1", "--env-kwargs", "episode_duration:0.5"])
    tracked = tmp_path / "td3" / "Hopper-VariableGain-Tracking-v0_1" / "final_model.zip"
    evaluate(["--model", str(runs["hopper"] / "final_model.zip"), "--compare", str(tracked), "--episodes", "1",
              "--out", str(tmp_path / "cmp")])
    metrics = json.loads((tmp_path / "cmp" / "metrics.json").read_text())
    assert "term/tracking" in metrics["Hopper-VariableGain-Tracking-v0_1"]["mean"]
    assert "term/tracking" not in metrics["Hopper-VariableGain-v0_1"]["mean"]  # its table cell is a dash
    assert "term/tracking" in capsys.readouterr().out
    with pytest.raises(SystemExit, match="--compare needs models of one robot, got HopperEnv, KukaCircleEnv"):
        evaluate(["--model", str(tracked), "--compare", str(runs["arm"] / "best_model.zip"), "--out", str(tmp_path)])


def test_reality_gap_runs_the_robots_perturbations_and_reports_the_change(runs, tmp_path, capsys):
    from sb3_vic.envs import HopperEnv

    evaluate(["--model", str(runs["hopper"] / "final_model.zip"), "--episodes", "2", "--reality-gap",
              "--out", str(tmp_path)])
    report = json.loads((tmp_path / "reality_gap.json").read_text())
    assert list(report["conditions"]) == ["ideal", *HopperEnv.reality_gaps]
    assert report["conditions"]["delay 4 ms"]["overrides"] == {"actuator": {"delay": 4}}
    ideal, delayed = report["conditions"]["ideal"]["mean"], report["conditions"]["delay 4 ms"]["mean"]
    assert ideal["return"] != delayed["return"]  # the perturbation acted
    printed = capsys.readouterr().out
    assert "delay 4 ms" in printed and f"({delayed['return'] - ideal['return']:+.3f})" in printed
    assert is_png(tmp_path / "reality_gap" / "delay_4_ms" / "impedance_profile.png")


def test_robustness_runs_the_arm_across_table_heights_with_solved_and_a_figure_each(runs, tmp_path):
    evaluate(["--model", str(runs["arm"] / "final_model.zip"), "--episodes", "1", "--robustness",
              "--out", str(tmp_path)])
    report = json.loads((tmp_path / "robustness.json").read_text())
    assert list(report["conditions"]) == ["table 0.80 m", "table 0.85 m", "table 0.90 m", "table 0.95 m",
                                          "table 1.00 m"]
    for label, condition in report["conditions"].items():
        assert {"solved", "circle_error", "in_contact"} <= set(condition["mean"])
        assert is_png(tmp_path / "robustness" / label.replace(" ", "_") / "table_force.png")


def test_a_saved_episode_gives_back_the_same_metrics_and_figures(runs, tmp_path):
    """What a sweep keeps of a trial's final episode (its model is not kept in git) is enough for the report."""
    for run in ("arm", "hopper"):
        _, (episode,) = evaluate_model(runs[run] / "final_model.zip", None, {}, [3])
        save_episode(tmp_path / f"{run}.npz", episode)
        loaded = load_episode(tmp_path / f"{run}.npz", episode.robot)
        assert (loaded.seed, loaded.dt, len(loaded.infos)) == (3, episode.dt, len(episode.infos))
        np.testing.assert_equal(episode_metrics(loaded), episode_metrics(episode))  # NaN where unmeasured
        assert loaded.robot.episode_figures({"saved": loaded.infos}, loaded.dt).keys() == \
            episode.robot.episode_figures({"run": episode.infos}, episode.dt).keys()


def test_compare_labels_tell_apart_runs_of_the_same_name_in_different_algorithm_folders():
    from pathlib import Path

    from sb3_vic.evaluate import labels

    assert labels([Path("logs/td3/Hopper-VariableGain-v0_1/best_model.zip"),
                   Path("logs/sac/Hopper-VariableGain-v0_1/best_model.zip")]) == [
        "td3/Hopper-VariableGain-v0_1", "sac/Hopper-VariableGain-v0_1"]
    assert labels([Path("a/X_1/m.zip"), Path("a/X_2/m.zip")]) == ["X_1", "X_2"]
    same = Path("a/X_1/m.zip")
    assert labels([same, same]) == ["X_1 #1", "X_1 #2"]  # the same model twice: only a number tells them apart


def test_evaluate_prints_whether_each_episode_met_the_solved_criteria(runs, tmp_path, capsys):
    evaluate(["--model", str(runs["hopper"] / "final_model.zip"), "--episodes", "2", "--out", str(tmp_path)])
    printed = capsys.readouterr().out
    episodes = json.loads((tmp_path / "metrics.json").read_text())["Hopper-VariableGain-v0_1"]["episodes"]
    solved = sum(bool(e["solved"]) for e in episodes)
    assert "solved, episode by episode" in printed and f"{solved} of 2" in printed


def test_training_and_evaluating_a_task_space_arm_leave_no_figure_open(tmp_path):
    """The evaluation callback logged the task's first figure and left the second (impedance_profile.png) open:
    a 300k-step run ended with matplotlib's "More than 20 figures" warning."""
    import matplotlib.pyplot as plt

    plt.close("all")
    train(["--algo", "td3", "--backend", "sb3", "--env", "sb3_vic/KukaCircleHeight-CartesianVariableGain-v0",
           "-f", str(tmp_path), *TINY[:2], "--eval-freq", "100", *TINY[4:], "--env-kwargs", "episode_duration:0.5"])
    assert plt.get_fignums() == []  # three evaluations, each with the task's two figures
    evaluate(["--model", str(tmp_path / "td3" / "KukaCircleHeight-CartesianVariableGain-v0_1" / "final_model.zip"),
              "--episodes", "1", "--out", str(tmp_path / "eval")])
    assert plt.get_fignums() == []
