# Type hints of the taugait module (the C++ classes of taugait._taugait and the Python helpers).
from os import PathLike
from typing import Callable, Dict, List, Optional, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]

class InvalidInput(ValueError): ...

class Substrate:
    num_inputs: int
    num_hidden: int
    num_outputs: int
    max_delay: int
    def links(self, stage: str) -> Dict[str, npt.NDArray[np.generic]]: ...
    def weights(self, stage: str) -> npt.NDArray[np.float64]: ...
    def delays(self, stage: str) -> npt.NDArray[np.float64]: ...

class Genome:
    method: str
    info: Dict[str, float]
    id: int
    nodes: int
    connections: int
    def decode(self, substrate: Optional[_Path] = None, method: Optional[str] = None) -> Substrate: ...

def load_genome(path: _Path) -> Genome: ...

class TrialResult:
    fitness: float
    fitness_distance: float
    fitness_frequency: float
    distance: float
    fell: bool
    fall_time: float
    leg_frequency: npt.NDArray[np.float64]
    time: npt.NDArray[np.float64]
    command: npt.NDArray[np.float64]
    position: npt.NDArray[np.float64]
    base_position: npt.NDArray[np.float64]
    base_orientation: npt.NDArray[np.float64]

class Trial:
    config_dir: str
    overrides: dict
    config: Dict[str, dict]
    joint_names: List[str]
    def __init__(self, config_dir: Optional[_Path] = None, overrides: Optional[dict] = None) -> None: ...
    def run(self, genome: Genome) -> TrialResult: ...

class StudyPlan:
    name: str
    description: str
    methods: List[str]
    runs: int
    generations: int
    population: int
    seed: int
    primary_endpoint: str
    config_dir: str
    source_commit: str
    setup_fingerprint: str

class StudyRun:
    method: str
    index: int
    seed: int
    dir: PathLike[str]
    id: str
    finished_generations: int

def read_table(path: _Path, frame: Optional[bool] = None) -> Union[Dict[str, np.ndarray], "object"]: ...

class Study:
    path: str
    plan: StudyPlan
    runs: List[StudyRun]
    name: str
    methods: List[str]
    def __init__(self, path: _Path) -> None: ...
    def run(self, run_id: str) -> StudyRun: ...
    def generations(self, run_id: str, frame: Optional[bool] = None) -> Union[Dict[str, np.ndarray], "object"]: ...
    def champion(self, run_id: str) -> Genome: ...
    def champions(self) -> Dict[str, Genome]: ...
    def analysis(self, frame: Optional[bool] = None) -> Dict[str, object]: ...
    def trial(self, overrides: Optional[dict] = None) -> Trial: ...

def evolve(method: str = "tau-hyperneat", generations: Optional[int] = None, population: Optional[int] = None,
           seed: int = 1, out: Optional[_Path] = None, resume: Optional[_Path] = None,
           config_dir: Optional[_Path] = None, neat: Optional[_Path] = None, threads: int = 0,
           callback: Optional[Callable[[dict], Optional[bool]]] = None) -> dict: ...
