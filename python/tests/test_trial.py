"""Trials from Python: the committed champions score what they scored, the CLI agrees bit for bit,
overrides change the physics as an experiment file would, and the GIL is released."""
import json
import subprocess
import threading

import numpy as np
import pytest

import taugait
from conftest import RESULTS

# Three committed champions, each with its study's own configs (the physics it was scored in).
CHAMPIONS = [
    ("paper-12", "tau-hyperneat-1"),
    ("paper-12", "hyperneat-1"),
    ("free-rhythm", "tau-hyperneat-2"),
]


@pytest.mark.parametrize("study,run", CHAMPIONS)
def test_a_trial_scores_a_committed_champion_as_its_file_and_the_cli_do(study, run, taugait_bin, isolated, tmp_path):
    configs = RESULTS / study / "configs"
    genome_file = RESULTS / study / run / "champion.genome.yaml"
    genome = taugait.load_genome(genome_file)
    result = taugait.Trial(config_dir=configs).run(genome)
    assert result.fitness == genome.info["fitness"]
    assert result.distance == genome.info["distance"]
    result_file = tmp_path / "result.json"
    cli = subprocess.run([taugait_bin, "run", str(genome_file), "--lockstep", "--config-dir", str(configs),
                          "--result", str(result_file)], capture_output=True, text=True, timeout=300)
    assert cli.returncode == 0, cli.stderr
    scored = json.loads(result_file.read_text())
    assert scored["fitness"] == result.fitness
    assert scored["distance"] == result.distance
    assert scored["fitness_distance"] == result.fitness_distance
    assert scored["fitness_frequency"] == result.fitness_frequency


def test_paper_12_tau_1_walks_its_recorded_distance_and_its_signals_are_arrays():
    trial = taugait.Trial(config_dir=RESULTS / "paper-12" / "configs")
    result = trial.run(taugait.load_genome(RESULTS / "paper-12" / "tau-hyperneat-1" / "champion.genome.yaml"))
    assert result.fitness == 10
    assert result.distance == 1.092070838735025
    ticks = len(result.time)
    assert ticks == round(trial.config["trial"]["duration"] * trial.config["trial"]["control_rate"])
    assert result.command.shape == (ticks, 9) and result.position.shape == (ticks, 9)
    assert result.base_position.shape == (ticks, 3) and result.base_orientation.shape == (ticks, 4)
    assert np.all(np.diff(result.time) > 0)
    assert len(trial.joint_names) == 9 and trial.joint_names[0] == "upper_left_hip"
    assert result.leg_frequency.shape == (5,)


def test_overrides_change_the_physics_as_an_experiment_file_would():
    configs = RESULTS / "paper-12" / "configs"
    genome = taugait.load_genome(RESULTS / "paper-12" / "tau-hyperneat-1" / "champion.genome.yaml")
    base = taugait.Trial(config_dir=configs)
    physics = base.config["physics"]
    slippery = taugait.Trial(config_dir=configs, overrides={"physics": {
        k: physics[k] * 0.7 for k in ("ground_friction", "foot_friction", "link_friction")}})
    assert slippery.config["physics"]["ground_friction"] == pytest.approx(physics["ground_friction"] * 0.7)
    a, b = base.run(genome), slippery.run(genome)
    assert a.distance != b.distance
    # An override that is nothing: the same trial, bit for bit.
    same = taugait.Trial(config_dir=configs, overrides={"physics": {"ground_friction": physics["ground_friction"]}})
    assert same.run(genome).distance == a.distance


def test_bad_input_raises_a_clear_exception():
    with pytest.raises(taugait.InvalidInput, match="unknown config 'phsyics'"):
        taugait.Trial(overrides={"phsyics": {"ground_friction": 0.7}})
    with pytest.raises(taugait.InvalidInput, match="ground_fricton"):
        taugait.Trial(overrides={"physics": {"ground_fricton": 0.7}})
    with pytest.raises(taugait.InvalidInput, match="is not a directory"):
        taugait.Trial(config_dir="/nonexistent/configs")
    with pytest.raises(taugait.InvalidInput, match="/nonexistent.genome.yaml"):
        taugait.load_genome("/nonexistent.genome.yaml")
    with pytest.raises(taugait.InvalidInput, match="character device"):
        taugait.load_genome("/dev/zero")
    with pytest.raises(TypeError):
        taugait.Trial(overrides={"physics": {"ground_friction": object()}})
    assert issubclass(taugait.InvalidInput, ValueError)


def test_the_gil_is_released_while_a_trial_runs():
    genome = taugait.load_genome(RESULTS / "paper-12" / "tau-hyperneat-1" / "champion.genome.yaml")
    trial = taugait.Trial(config_dir=RESULTS / "paper-12" / "configs")
    count = [0]
    done = threading.Event()

    def spin():
        while not done.is_set():
            count[0] += 1

    t = threading.Thread(target=spin)
    t.start()
    before = count[0]
    result = trial.run(genome)
    during = count[0] - before
    done.set()
    t.join()
    assert during > 1000, "another Python thread could not run while the trial ran"
    # Trials on two threads at once give what they give one after the other.
    results = [None, None]
    threads = [threading.Thread(target=lambda i=i: results.__setitem__(i, trial.run(genome))) for i in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert [r.distance for r in results] == [result.distance] * 2
