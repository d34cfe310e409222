"""Type stubs of the clod package (docs/python.md): the public API with its docstrings."""
import os
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str
git_revision: str

PathLike = Union[str, os.PathLike[str]]
Overrides = Union[Mapping[str, Any], Sequence[str], None]
Table = Any  # a pandas.DataFrame when pandas is importable, else a numpy structured array


class ScenarioError(ValueError):
    """Bad input (the command line's exit code 2). ``str(e)`` is the line `clod` prints after
    ``clod: error: ``; ``file``, ``line`` (0 when not known) and ``key`` (the dotted key path)
    say where, ``message`` what."""
    file: str
    line: int
    key: str
    message: str


class RunAborted(RuntimeError):
    """The blow-up checks stopped a run (exit code 3): step, time, body and the likely cause."""


class ClodWarning(UserWarning):
    """A warning of the scenario or the run (``clod: warning: ...`` on the command line)."""


class Scenario:
    """A scenario read and validated by the loader of ``clod run``."""

    @classmethod
    def load(cls, path: PathLike, set: Overrides = None) -> "Scenario":
        """Reads a scenario file; ``set`` overrides keys as ``--set KEY=VALUE`` does.
        Raises ScenarioError with the file, line and key of the problem."""

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], base_dir: Optional[PathLike] = None,
                  name: str = "<dict>", set: Overrides = None) -> "Scenario":
        """A scenario from a dict with the keys of a scenario file; relative paths are relative
        to ``base_dir`` (default: the working folder); an error's line counts lines of
        ``text_of(d)``."""

    @staticmethod
    def text_of(d: Mapping[str, Any]) -> str:
        """The YAML (JSON) text from_dict gives the loader."""

    source: str
    overrides: list[str]
    digest: str
    duration: float
    warnings: list[str]
    geometries: list[str]
    materials: list[str]
    templates: list[str]

    def check(self) -> dict[str, Any]:
        """What ``clod check`` prints, as a dict: bodies, spheres, smallest_radius,
        rayleigh_step, time_step, rayleigh_fraction, time_step_from, hertz_time, steps, skin,
        candidate_pairs, wall_pairs, templates, factories, pairs, cohesion, bonds, memory_bytes,
        warnings, ..."""


class Results:
    """A results folder of a run, an experiment or a sweep; files are read when first asked."""

    folder: str
    report: Optional[dict[str, Any]]
    """What clod.run measured (steps, wall_seconds, body_steps_per_second, checkpoints, ...)."""

    def __init__(self, folder: PathLike, pandas: Optional[bool] = None) -> None:
        """``pandas``: CSV files as DataFrames (default when pandas imports) or structured
        arrays."""

    def path(self, *parts: str) -> str: ...
    @property
    def run(self) -> Optional[dict[str, Any]]:
        """run.json."""
    @property
    def summary(self) -> Optional[dict[str, Any]]:
        """summary.json (a run's loads, or a sweep's statistics)."""
    @property
    def experiment(self) -> Optional[dict[str, Any]]:
        """experiment.json of an experiment's folder."""
    @property
    def headline(self) -> dict[str, float]:
        """The experiment's headline figures, {key: value}."""
    @property
    def status(self) -> Optional[str]:
        """running, finished, failed or interrupted."""
    @property
    def timeseries(self) -> Table:
        """timeseries.csv."""
    @property
    def final(self) -> Table:
        """final.csv, one row per body sorted by id."""
    @property
    def bonds(self) -> Optional[Table]:
        """bonds.csv, None when no bond formed."""
    @property
    def cases(self) -> Table:
        """cases.csv of a sweep."""
    @property
    def summary_table(self) -> Table:
        """summary.csv of a sweep."""
    def geometry_force(self, geometry: str) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(time, |F|) of one geometry from timeseries.csv."""
    @property
    def checkpoints(self) -> list[str]:
        """Checkpoint files, lowest step first."""
    @property
    def vtk(self) -> dict[str, list[tuple[float, str]]]:
        """{series: [(time, .vtu path), ...]} from vtk/*.pvd."""
    @property
    def case_names(self) -> list[str]:
        """The case folders of a sweep."""
    def case(self, name: str) -> "Results":
        """One case of a sweep."""


class ResultDict(dict[str, Any]):
    """A dict read from experiment.json or summary.json, with its folder."""
    folder: str
    exit_code: int
    def results(self) -> Results:
        """The folder as Results."""


def run(scenario: Union[Scenario, PathLike, Mapping[str, Any]], out: Optional[PathLike] = None,
        threads: Optional[int] = None,
        progress: Union[Callable[[dict[str, Any]], Any], bool, None] = None,
        progress_every: float = 1.0, set: Overrides = None, restart: Optional[PathLike] = None,
        resume: bool = False) -> Results:
    """Runs a scenario to its duration as ``clod run`` does (the same driver and files) and
    returns its Results. ``progress(dict)`` is called every ``progress_every`` s of wall time and
    at the end; if it raises (or on KeyboardInterrupt) the run stops at the end of a step with a
    checkpoint and run.json "interrupted", and the exception propagates. The GIL is released
    while stepping."""


class Simulation:
    """A simulation stepped from Python. Arrays are read-only views of the engine's stores (no
    copy), valid until the next step, one row per body in the engine's current order (``ids``:
    the stable body id of each row)."""

    scenario: Scenario
    out: Optional[str]

    def __init__(self, scenario: Union[Scenario, PathLike, Mapping[str, Any]],
                 restart: Optional[PathLike] = None, out: Optional[PathLike] = None,
                 set: Overrides = None) -> None:
        """``restart``: a checkpoint to continue from; ``out``: where a KeyboardInterrupt writes
        its checkpoint (``out/checkpoints/``)."""

    def step(self, n: int = 1, threads: Optional[int] = None) -> int:
        """n steps with the GIL released; KeyboardInterrupt ends the call at the end of a step.
        Raises RunAborted when a body's speed shows a blow-up."""
    def advance(self, seconds: float, threads: Optional[int] = None) -> int:
        """Steps for ``seconds`` of simulated time."""
    def run(self, threads: Optional[int] = None) -> int:
        """Steps to the scenario's duration."""

    time: float
    step_count: int
    dt: float
    steps_total: int
    body_count: int
    sphere_count: int
    geometries: list[str]
    positions: npt.NDArray[np.float64]
    """(bodies, 3) m, centres of mass."""
    velocities: npt.NDArray[np.float64]
    angular_velocities: npt.NDArray[np.float64]
    forces: npt.NDArray[np.float64]
    """(bodies, 3) N, the contact force of the last step."""
    torques: npt.NDArray[np.float64]
    orientations: npt.NDArray[np.float64]
    """(bodies, 4) quaternions w, x, y, z."""
    masses: npt.NDArray[np.float64]
    scales: npt.NDArray[np.float64]
    ids: npt.NDArray[np.int64]
    template_indices: npt.NDArray[np.int32]
    sphere_positions: npt.NDArray[np.float64]
    sphere_radii: npt.NDArray[np.float64]
    sphere_bodies: npt.NDArray[np.int32]
    loads: npt.NDArray[np.float64]
    """(geometries, 2, 3): force (N) and torque (N m) on each geometry."""

    def load(self, geometry: str) -> dict[str, Any]:
        """{"force": (3,), "torque": (3,), "f": |F|} on one geometry (copies)."""
    def mesh_vertices(self, geometry: str) -> npt.NDArray[np.float64]:
        """(vertices, 3) m of a mesh geometry now (view)."""
    def mesh_triangles(self, geometry: str) -> npt.NDArray[np.int32]:
        """(triangles, 3) vertex indices (view)."""
    def set_velocity(self, geometry: str, velocity: Iterable[float]) -> None:
        """From now on the mesh translates at ``velocity`` (m/s); the position is continuous."""
    def geometry_velocity(self, geometry: str) -> npt.NDArray[np.float64]:
        """m/s, the translation velocity now."""
    def kinetic_energy(self) -> float: ...
    def contact_count(self) -> int: ...
    def max_overlap(self) -> float: ...
    def step_ratio(self) -> float:
        """dt x the largest contact frequency bound of any body (timeseries.csv step_ratio)."""
    def audit_neighbors(self) -> dict[str, int]:
        """Brute-force check of the neighbour lists: touching and missed pairs, walls, triangles."""
    def checkpoint(self, path: PathLike) -> int:
        """Writes a checkpoint; returns its size in bytes."""
    def write_final_csv(self, path: PathLike) -> None: ...
    def write_vtu(self, path: PathLike) -> None: ...


def experiment_names() -> list[str]:
    """The virtual experiments."""


def experiment_keys(name: str) -> list[dict[str, Any]]:
    """Every key of an experiment: key, default, unit, help, min, max, ours."""


def experiment(name: str, profile: str = "original", magnification: float = 1000.0,
               opener: Optional[PathLike] = None, speed: Optional[float] = None,
               replicate: int = 1, out: Optional[PathLike] = None,
               cache: Optional[PathLike] = None, set: Overrides = None,
               threads: Optional[int] = None, quiet: bool = True) -> ResultDict:
    """One virtual experiment as ``clod experiment`` runs it; returns experiment.json."""


def sweep(study: PathLike, out: Optional[PathLike] = None, jobs: Optional[int] = None,
          threads: Optional[int] = None, cache: Optional[PathLike] = None,
          shard: Optional[tuple[int, int]] = None, dry_run: bool = False,
          aggregate: bool = False, quiet: bool = True) -> ResultDict:
    """A study's matrix as ``clod sweep`` runs it; returns summary.json."""
