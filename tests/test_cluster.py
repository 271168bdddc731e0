"""A real two-node Ray cluster on this machine (loopback only): a sweep joins it with ``--address``,
its trials land on both nodes and reach the out folder, it resumes and is reported; a node that
dies mid-sweep loses only its running trial, which is retried; an unreachable address fails fast."""

import json
import socket
import threading
import time

import pytest

from sb3_vic.config import ConfigError
from sb3_vic.report import report
from sb3_vic.sweep import run_sweep

ray = pytest.importorskip("ray")
from ray.cluster_utils import Cluster  # noqa: E402

LOOPBACK = "127.0.0.1"


def sweep_config(tmp_path, seeds, n_timesteps=300):
    return {"out": str(tmp_path / "sweep"), "algo": "td3", "n_timesteps": n_timesteps, "seeds": seeds,
            "eval_freq": 150, "eval_episodes": 1,
            "arms": [{"env": "sb3_vic/Hopper-FixedGain-v0", "env_kwargs": {"episode_duration": 0.5},
                      "hyperparams": {"learning_starts": 100, "batch_size": 32}}]}


@pytest.fixture
def cluster():
    """A head node and a second node, one CPU each, both on the loopback address."""
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 1, "node_ip_address": LOOPBACK,
                                                            "include_dashboard": False})
    worker = cluster.add_node(num_cpus=1, node_ip_address=LOOPBACK)
    cluster.wait_for_nodes()
    yield cluster, worker
    cluster.shutdown()


def records(tmp_path):
    return [json.loads(p.read_text()) for p in sorted((tmp_path / "sweep" / "trials").glob("*/result.json"))]


@pytest.mark.slow
def test_a_sweep_on_two_nodes_resumes_and_reports(cluster, tmp_path):
    head, _ = cluster
    sweep = sweep_config(tmp_path, [0, 1])
    assert run_sweep(sweep, address=head.address)["done"] == 2
    done = records(tmp_path)
    assert len({r["node"] for r in done}) == 2  # one trial on each node
    for record in done:  # every trial's files reached the out folder
        run = tmp_path / "sweep" / "trials" / record["trial"] / record["run_dir"]
        assert (run / "final_model.zip").is_file() and (run / "evaluations.npz").is_file()
        assert 0.0 <= record["final_metrics"]["solved"] <= 1.0
    assert run_sweep(sweep, address=head.address) == {"total": 2, "skipped": 2, "done": 0, "failed": 0,
                                                      "not_started": 0}
    grown = {**sweep, "seeds": [0, 1, 2]}
    assert run_sweep(grown, address=head.address)["done"] == 1
    out = report(tmp_path / "sweep")
    assert "| td3 Hopper-FixedGain-v0 episode_duration=0.5 | 3 |" in (out / "report.md").read_text()


def test_a_node_that_dies_mid_sweep_loses_only_its_running_trial_which_is_retried(cluster, tmp_path):
    head, worker = cluster
    sweep = sweep_config(tmp_path, [0, 1])
    removed, sweep_over = threading.Event(), threading.Event()

    def remove_the_second_node_once_a_trial_runs_on_it():
        """A trial holds the second node's one CPU: Ray's per-node resource state, not a timing guess (the head's
        trial may finish before the second node's starts)."""
        from ray._private.state import available_resources_per_node

        while not (removed.is_set() or sweep_over.is_set()):
            free = available_resources_per_node().get(worker.node_id) if ray.is_initialized() else None
            if free is not None and free.get("CPU", 0.0) == 0.0:  # a resource with nothing free is left out
                head.remove_node(worker)
                removed.set()
            time.sleep(0.05)

    killer = threading.Thread(target=remove_the_second_node_once_a_trial_runs_on_it)
    killer.start()
    try:
        counts = run_sweep(sweep, address=head.address)
    finally:  # a sweep that raises must not leave the thread polling
        sweep_over.set()
        killer.join()
    assert removed.is_set()
    assert counts["done"] == 2 and counts["failed"] == 0
    done = records(tmp_path)
    # the trial on the removed node was lost and run again on the head, after the head's own trial
    assert [r["node"] for r in done] == [head.head_node.node_id] * 2
    assert len(done) == 2 and all(r["attempt"] == 1 for r in done)  # Ray re-ran it: not a failure of the trial


def test_an_unreachable_address_is_a_one_line_error_within_30_s(tmp_path):
    with socket.socket() as probe:  # a loopback port that nothing listens on
        probe.bind((LOOPBACK, 0))
        port = probe.getsockname()[1]
    start = time.time()
    with pytest.raises(ConfigError, match=f"cannot reach a Ray cluster at {LOOPBACK}:{port}: Connection refused"):
        run_sweep(sweep_config(tmp_path, [0]), address=f"{LOOPBACK}:{port}")
    assert time.time() - start < 30
