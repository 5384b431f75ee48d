"""Evolution in this process: the same run as `taugait evolution --local`, a callback that stops
it (and a resume that goes on), and bad input refused."""
import os
import subprocess

import pytest

import taugait
from conftest import SOURCE


def without_timing(path):
    """generations.csv without its wall-clock columns (seconds, evaluations per second)."""
    with open(path) as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    keep = [i for i, name in enumerate(rows[0]) if name not in ("seconds", "evaluations_per_second")]
    return [[r[i] for i in keep] for r in rows]


def test_an_evolution_here_is_the_cli_local_run_bit_for_bit(tmp_path, taugait_bin, isolated):
    ours = taugait.evolve(method="tau-hyperneat", generations=2, population=6, seed=3, out=tmp_path / "py")
    assert ours["generations_done"] == 2 and not ours["stopped"]
    cli = subprocess.run([taugait_bin, "evolution", "--local", "--method", "tau-hyperneat", "--generations", "2",
                          "--population", "6", "--seed", "3", "--out", str(tmp_path / "cli"), "--no-plot"],
                         capture_output=True, text=True, timeout=300)
    assert cli.returncode == 0, cli.stderr
    for f in ("checkpoint.yaml", "champion.genome.yaml"):
        with open(tmp_path / "py" / f) as a, open(tmp_path / "cli" / f) as b:
            assert a.read() == b.read(), f
    assert without_timing(tmp_path / "py" / "generations.csv") == without_timing(tmp_path / "cli" / "generations.csv")


def test_a_callback_sees_each_generation_and_can_stop_the_run(tmp_path):
    seen = []

    def progress(p):
        seen.append(p)
        return p["generation"] < 2  # stop after the second generation

    out = tmp_path / "run"
    r = taugait.evolve(generations=5, population=6, seed=4, out=out, callback=progress)
    assert r["stopped"] and r["generations_done"] == 2
    assert [p["generation"] for p in seen] == [1, 2]
    assert all(0 <= p["mean_fitness"] <= p["best_fitness"] <= 10 for p in seen)
    assert os.path.exists(out / "checkpoint.yaml")
    # It goes on from its checkpoint, as `taugait evolve --resume` would.
    more = taugait.evolve(resume=out)
    assert more["generations_done"] == 5 and not more["stopped"]
    assert taugait.load_genome(out / "champion.genome.yaml").info["fitness"] == more["best_fitness_ever"]


def test_bad_input_to_evolve_is_refused_by_name(tmp_path):
    with pytest.raises(taugait.InvalidInput, match="'nope'"):
        taugait.evolve(method="nope", generations=1, population=4, out=tmp_path / "a")
    with pytest.raises(taugait.InvalidInput, match="population"):
        taugait.evolve(generations=1, population=0, out=tmp_path / "b")
    with pytest.raises(taugait.InvalidInput, match="not both"):
        taugait.evolve(out=tmp_path / "c", resume=tmp_path / "c")
    with pytest.raises(taugait.InvalidInput, match="is not empty"):
        (tmp_path / "d").mkdir()
        (tmp_path / "d" / "mine.txt").write_text("mine")
        taugait.evolve(generations=1, population=4, out=tmp_path / "d")
    with pytest.raises(ZeroDivisionError):
        taugait.evolve(generations=2, population=4, out=tmp_path / "e", callback=lambda p: 1 / 0)
    assert os.path.exists(tmp_path / "e" / "checkpoint.yaml"), "what was computed before the error is kept"
