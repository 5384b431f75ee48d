"""Genomes decode into substrates as numpy arrays; a committed study loads with its runs, tables
and champions."""
import numpy as np
import pytest

import taugait
from conftest import RESULTS, SOURCE


def test_a_tau_genome_decodes_into_weights_and_delays():
    genome = taugait.load_genome(RESULTS / "paper-12" / "tau-hyperneat-1" / "champion.genome.yaml")
    assert genome.method == "tau-hyperneat" and genome.info["fitness"] == 10
    s = genome.decode()
    assert (s.num_inputs, s.num_outputs) == (11, 9) and s.num_hidden > 0
    for stage, shape in (("input_hidden", (s.num_hidden, s.num_inputs)), ("hidden_output", (s.num_outputs, s.num_hidden))):
        links, w, d = s.links(stage), s.weights(stage), s.delays(stage)
        assert w.shape == shape and d.shape == shape
        assert len(links["weight"]) > 0
        # The dense matrices hold exactly the links.
        assert np.array_equal(w[links["target"], links["source"]], links["weight"])
        assert np.array_equal(d[links["target"], links["source"]], links["delay"].astype(float))
        assert np.all((links["delay"] >= 0) & (links["delay"] <= s.max_delay))
        assert np.isnan(d).sum() == d.size - len(links["weight"])
    with pytest.raises(ValueError, match="stage must be"):
        s.links("hidden")
    with pytest.raises(taugait.InvalidInput, match="tau-hyperneat"):
        genome.decode(method="nope")
    # The same CPPN as tau-zero: the same weights, every delay 0.
    zero = genome.decode(method="tau-zero")
    assert np.array_equal(zero.links("input_hidden")["weight"], s.links("input_hidden")["weight"])
    assert not zero.links("input_hidden")["delay"].any()


def test_a_committed_study_loads_with_its_runs_tables_and_champions():
    study = taugait.Study(RESULTS / "paper-12")
    assert study.methods == ["hyperneat", "tau-hyperneat"]
    assert len(study.runs) == 24 and study.plan.generations == 100
    assert study.run("tau-hyperneat-1").seed == study.plan.seed
    g = study.generations("tau-hyperneat-1", frame=False)
    assert len(g["generation"]) == 100 and g["generation"][-1] == 99
    assert g["mean_fitness"].dtype == np.float64
    tables = study.analysis(frame=False)
    assert {"runs", "fitness_by_generation", "coordination", "champion_links"} <= set(tables)
    assert len(study.champions()) == 24
    assert study.champion("hyperneat-3").method == "hyperneat"
    with pytest.raises(taugait.InvalidInput, match="has no run 'tau-hyperneat-13'"):
        study.run("tau-hyperneat-13")
    with pytest.raises(taugait.InvalidInput, match="not a study directory"):
        taugait.Study(SOURCE / "configs")


def test_tables_are_data_frames_when_pandas_is_there_and_dicts_when_asked():
    path = RESULTS / "paper-12" / "tau-hyperneat-1" / "generations.csv"
    import pandas  # scripts/setup.sh installs Debian's python3-pandas
    table = taugait.read_table(path)
    assert isinstance(table, pandas.DataFrame) and table.shape[0] == 100
    assert table["mean_fitness"].dtype == "float64"
    runs = taugait.Study(RESULTS / "paper-12").analysis()["runs"]
    assert isinstance(runs, pandas.DataFrame) and len(runs) == 24
    assert isinstance(taugait.read_table(path, frame=False), dict)
    with pytest.raises(taugait.InvalidInput, match="no table"):
        taugait.read_table(path.with_name("nope.csv"))
