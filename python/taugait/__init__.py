"""taugait from Python: genomes, trials, studies and evolutions of the Quadratot's gaits.

Everything runs in this process on the C++ core (no DDS):

    import taugait
    genome = taugait.load_genome("docs/results/paper-12/tau-hyperneat-1/champion.genome.yaml")
    result = taugait.Trial(config_dir="docs/results/paper-12/configs").run(genome)
    result.fitness, result.position.shape          # 10.0, (961, 9)

Errors are exceptions carrying the C++ message: taugait.InvalidInput (a ValueError) for input the
library refuses.
"""
from __future__ import annotations

import csv
import os
import tempfile
from typing import Callable, Dict, List, Optional, Union

import numpy as np

from ._taugait import (  # noqa: F401  (the public API)
    Genome,
    InvalidInput,
    StudyPlan,
    StudyRun,
    Substrate,
    Trial,
    TrialResult,
    load_genome,
)
from . import _taugait

__all__ = ["Genome", "InvalidInput", "Study", "StudyPlan", "StudyRun", "Substrate", "Trial", "TrialResult",
           "evolve", "load_genome", "read_table"]

PathLike = Union[str, "os.PathLike[str]"]


def _column(values: List[str]) -> np.ndarray:
    """A CSV column as float64 when every cell is a number (empty cells NaN), else as text."""
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=object)


def read_table(path: PathLike, frame: Optional[bool] = None):
    """A CSV file with a header as a dict of numpy columns, or a pandas DataFrame.

    frame=None gives a DataFrame when pandas can be imported, frame=True insists on one, and
    frame=False always gives the dict. InvalidInput names the file and line of a ragged row.
    """
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise InvalidInput(f"no table '{path}'")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise InvalidInput(f"'{path}' is empty: expected a CSV header")
    header, body = rows[0], [r for r in rows[1:] if r]
    for n, r in enumerate(body, start=2):
        if len(r) != len(header):
            raise InvalidInput(f"'{path}' line {n}: {len(r)} cells, the header has {len(header)}")
    columns = {name: _column([r[i] for r in body]) for i, name in enumerate(header)}
    if frame is False:
        return columns
    try:
        import pandas as pd  # optional
    except ImportError:
        if frame:
            raise
        return columns
    return pd.DataFrame(columns)


class Study:
    """A study directory made by `taugait experiment run`: its plan, runs, champions and tables."""

    def __init__(self, path: PathLike):
        self.path = os.path.abspath(os.fspath(path))
        self.plan: StudyPlan = _taugait._read_study(self.path)
        self.runs: List[StudyRun] = list(_taugait._study_runs(self.plan, self.path))

    @property
    def name(self) -> str:
        return self.plan.name

    @property
    def methods(self) -> List[str]:
        return list(self.plan.methods)

    def run(self, run_id: str) -> StudyRun:
        """The run named '<method>-<index>', e.g. 'tau-hyperneat-1'."""
        for r in self.runs:
            if r.id == run_id:
                return r
        raise InvalidInput(f"study '{self.name}' has no run '{run_id}' (runs: {', '.join(r.id for r in self.runs)})")

    def generations(self, run_id: str, frame: Optional[bool] = None):
        """A run's generations.csv: best/mean/std of F, F_d and F_m, species, ... per generation."""
        return read_table(os.path.join(self.run(run_id).dir, "generations.csv"), frame)

    def champion(self, run_id: str) -> Genome:
        """A run's champion genome."""
        return load_genome(os.path.join(self.run(run_id).dir, "champion.genome.yaml"))

    def champions(self) -> Dict[str, Genome]:
        """Every run's champion that exists, by run id."""
        return {r.id: load_genome(os.path.join(r.dir, "champion.genome.yaml")) for r in self.runs
                if os.path.exists(os.path.join(r.dir, "champion.genome.yaml"))}

    def analysis(self, frame: Optional[bool] = None) -> Dict[str, object]:
        """The analysis tables (analysis/*.csv) by name: runs, fitness_by_generation, coordination, ..."""
        d = os.path.join(self.path, "analysis")
        if not os.path.isdir(d):
            raise InvalidInput(f"'{self.path}' has no analysis/ (run `taugait experiment analyze {self.path}`)")
        return {f[:-4]: read_table(os.path.join(d, f), frame) for f in sorted(os.listdir(d)) if f.endswith(".csv")}

    def trial(self, overrides: Optional[dict] = None) -> Trial:
        """A Trial on the study's own configs (the physics its runs were scored in)."""
        return Trial(config_dir=self.plan.config_dir, overrides=overrides)

    def __repr__(self) -> str:
        return f"<taugait.Study {self.name}: {len(self.runs)} runs of {', '.join(self.methods)}>"


def evolve(method: str = "tau-hyperneat", generations: Optional[int] = None, population: Optional[int] = None,
           seed: int = 1, out: Optional[PathLike] = None, resume: Optional[PathLike] = None,
           config_dir: Optional[PathLike] = None, neat: Optional[PathLike] = None, threads: int = 0,
           callback: Optional[Callable[[dict], Optional[bool]]] = None) -> dict:
    """An evolution in this process, as `taugait evolution --local` runs it (same seed, same run).

    It writes a run directory (`out`, default a new temporary directory) that `taugait evolve
    --resume` and `taugait run` read. After each generation `callback(progress)` is called with
    the generation's numbers (generation, best_fitness, mean_fitness, species, ...); returning
    False stops the run there (its checkpoint is kept; resume it with resume=dir). Returns the
    run directory, run id, generations done and whether the callback stopped it. The GIL is
    released while a generation's trials run (on `threads` threads, 0 = one per core).
    """
    if out is not None and resume is not None:
        raise InvalidInput("give out= for a new run or resume= for an old one, not both")
    if out is None and resume is None:
        out = os.path.join(tempfile.mkdtemp(prefix="taugait-evolve-"), "run")
    if callback is not None and not callable(callback):
        raise TypeError("callback must be callable")
    for name, value in (("generations", generations), ("population", population)):
        if value is not None and (not isinstance(value, int) or value < 1):
            raise InvalidInput(f"{name} must be a whole number of at least 1, not {value!r}")
    if not isinstance(seed, int) or seed < 0:
        raise InvalidInput(f"seed must be a whole number of at least 0, not {seed!r}")
    return _taugait._evolve(method, generations, population, seed, os.fspath(out) if out else "",
                            os.fspath(resume) if resume else "", os.fspath(config_dir) if config_dir else "",
                            os.fspath(neat) if neat else "", threads, callback)
