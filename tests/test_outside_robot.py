"""A robot of the user's own, in a module outside the package, through every command line: ``--env MODULE:ID``
(gymnasium's form) in train (with no zoo entry of its own), evaluate, export and sweep (whose Ray workers import
the module too); an unknown id says how to make such a robot visible; ``register_robot`` refuses a robot with a
missing piece in one line, after building one env of it."""

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from gymnasium import spaces
from lever import LeverEnv

from sb3_vic.envs import HopperEnv, KukaCircleEnv
from sb3_vic.registration import check_robot, register_robot

TESTS = Path(__file__).resolve().parent
MODULE = """from lever import LeverEnv
from sb3_vic.registration import register_robot

register_robot("MyLever", LeverEnv)
"""
ID = "my_lever:sb3_vic/MyLever-VariableGain-v0"


def cli(folder: Path, module: str, *args: str) -> subprocess.CompletedProcess:
    """``python -m sb3_vic.<module> ARGS`` in ``folder``, where the user's ``my_lever.py`` lies."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, [str(TESTS), os.environ.get("PYTHONPATH")]))}
    return subprocess.run([sys.executable, "-m", f"sb3_vic.{module}", *args], cwd=folder, capture_output=True,
                          text=True, env=env)


@pytest.fixture
def user_folder(tmp_path):
    (tmp_path / "my_lever.py").write_text(MODULE)
    return tmp_path


@pytest.mark.slow
def test_an_outside_robot_trains_evaluates_exports_and_sweeps_through_the_clis(user_folder):
    trained = cli(user_folder, "train", "--env", ID, "-n", "300", "--no-progress", "--hyperparams",
                  "learning_starts:100", "batch_size:32")
    assert trained.returncode == 0, trained.stderr
    lines = trained.stdout.splitlines()
    # no zoo entry of its own: the first lines say where its hyperparameters came from
    assert "hyperparams: td3.yml's default entry: it has no entry for sb3_vic/MyLever-VariableGain-v0, nor does " \
           "LeverEnv.zoo_entries" in lines
    run = user_folder / "logs" / "td3" / "MyLever-VariableGain-v0_1"
    assert (run / "best_model.zip").is_file()  # evaluated at the end of a run shorter than --eval-freq
    evaluated = cli(user_folder, "evaluate", "--model", str(run / "best_model.zip"), "--episodes", "1")
    assert evaluated.returncode == 0, evaluated.stderr
    metrics = json.loads((run / "evaluation" / "metrics.json").read_text())
    assert "force_error" in metrics["MyLever-VariableGain-v0_1"]["mean"]
    exported = cli(user_folder, "export", str(run))
    assert exported.returncode == 0, exported.stderr
    assert json.loads((run / "export" / "policy.json").read_text())["env_id"] == ID
    backend = "backend: sbx\n" if importlib.util.find_spec("sbx") else ""  # SBX's sweep too, where installed
    (user_folder / "sweep.yml").write_text(f"out: sweep\nalgo: td3\n{backend}n_timesteps: 300\nseeds: [0]\n"
                                           "eval_freq: 150\n"
                                           f"eval_episodes: 1\narms:\n  - env: {ID}\n"
                                           "    hyperparams: {learning_starts: 100, batch_size: 32}\n")
    swept = cli(user_folder, "sweep", "sweep.yml", "--max-workers", "1")
    assert swept.returncode == 0, swept.stderr
    assert swept.stdout.strip().splitlines()[-1] == "1 trials done, 0 skipped (finished before)"
    (trial,) = (user_folder / "sweep" / "trials").iterdir()
    ran = yaml.safe_load((trial / "attempt_1" / "config.yml").read_text())
    assert json.loads((trial / "result.json").read_text())["status"] == "done" and ran["env_id"] == ID
    assert ran["backend"] == ("sbx" if backend else "sb3")
    reported = cli(user_folder, "report", "sweep")  # the report draws the robot's own figure of its best trial
    assert reported.returncode == 0, reported.stderr
    assert list((user_folder / "sweep" / "report" / "best_episodes").glob("*/plate_force.png")) or list(
        (user_folder / "sweep" / "report" / "best_episodes").glob("*/scale_force.png"))


def test_an_unknown_id_says_how_to_make_an_outside_robot_visible(user_folder):
    result = cli(user_folder, "train", "--env", "sb3_vic/MyLever-VariableGain-v0")
    assert result.returncode != 0 and "Traceback" not in result.stderr
    assert "A robot of your own registers its ids when its module is imported: give --env MODULE:ID" in result.stderr
    missing = cli(user_folder, "train", "--env", "no_such_module:sb3_vic/MyLever-VariableGain-v0")
    assert missing.stderr.strip().splitlines()[-1] == (
        "sb3_vic.train: error: --env no_such_module:sb3_vic/MyLever-VariableGain-v0: cannot import "
        "'no_such_module': ModuleNotFoundError: No module named 'no_such_module'")


class NoObservationSpace(LeverEnv):
    def __init__(self, render_mode=None):
        super().__init__(render_mode=render_mode)
        del self.observation_space


class MetricsOfAMissingKey(LeverEnv):
    @classmethod
    def episode_metrics(cls, infos, dt):
        return {"force_error": float(np.mean([i["force_sensor"] for i in infos]))}


class SolvedByAnUnknownMetric(LeverEnv):
    solved_criteria = {"pressure": ("<", 1.0)}


class WrongObservationShape(LeverEnv):
    def __init__(self, render_mode=None):
        super().__init__(render_mode=render_mode)
        self.observation_space = spaces.Box(-np.inf, np.inf, (4,), dtype=np.float32)


@pytest.mark.parametrize("robot, message", [
    (NoObservationSpace, "NoObservationSpace cannot be registered as a robot: its __init__ must set "
                         "observation_space to a flat gymnasium Box after super().__init__"),
    (MetricsOfAMissingKey, "MetricsOfAMissingKey cannot be registered as a robot: episode_metrics reads "
                           "info['force_sensor'], which a step's info lacks (give it in _step_info)"),
    (SolvedByAnUnknownMetric, "SolvedByAnUnknownMetric cannot be registered as a robot: solved_criteria name "
                              "['pressure'], which episode_metrics does not give (it gives ['force_error'])"),
    (WrongObservationShape, "WrongObservationShape cannot be registered as a robot: _observe gives shape (3,), "
                            "its observation_space (4,)"),
])
def test_register_robot_builds_one_env_and_refuses_a_missing_piece_in_one_line(robot, message):
    with pytest.raises(ValueError) as error:
        register_robot("Broken", robot)
    assert str(error.value).startswith(message) and "\n" not in str(error.value)


@pytest.mark.parametrize("robot, kwargs", [(HopperEnv, {}), (KukaCircleEnv, {"table_height_range": (0.8, 1.0)})])
def test_the_packages_own_robots_pass_the_check(robot, kwargs):
    check_robot(robot, kwargs)


def test_the_base_class_switches_the_default_motors_off():
    """A robot that forgets pybullet's velocity motors (the lever here no longer switches them off itself) still
    moves under torque: left on, they held the joints at their start angles, with no error."""
    env = LeverEnv(start_range=(-0.3, -0.3))
    env.reset(seed=0)
    zero = np.zeros(1)
    for _ in range(10):
        info = env.step({"q_des": zero, "kp": zero, "kd": zero, "tau_ff": zero})[4]
    assert info["q"][0] > -0.25  # it fell under gravity
    env.close()
