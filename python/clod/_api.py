"""Scenario, run, Simulation, experiment and sweep: the package's layer over clod._clod."""
import json
import os
import shutil
import warnings

import numpy as np

from . import _clod
from ._errors import ClodWarning
from ._results import Results


def _yaml_value(value):
    """A Python value as the text of a ``--set KEY=VALUE`` override (YAML; JSON is YAML)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, str):
        return value
    return json.dumps(value, default=_json_default)


def _json_default(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, os.PathLike):
        return os.fspath(o)
    raise TypeError("%r cannot go into a scenario" % (o,))


def _overrides(set):
    """``set=`` as KEY=VALUE strings: a dict {key: value}, or a list of "KEY=VALUE" strings."""
    if set is None:
        return []
    if isinstance(set, dict):
        return ["%s=%s" % (k, _yaml_value(v)) for k, v in set.items()]
    return [str(s) for s in set]


def _threads(threads):
    return 0 if threads is None else int(threads)


class Scenario:
    """A scenario read and validated by the loader of ``clod run`` (the same checks, the same
    messages): bad input raises :class:`clod.ScenarioError` with ``file``, ``line`` and ``key``."""

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, path, set=None):
        """Reads a scenario file; ``set`` overrides keys as ``--set`` does ({key: value})."""
        return cls(_clod.Scenario.load(os.fspath(path), _overrides(set)))

    @classmethod
    def from_dict(cls, d, base_dir=None, name="<dict>", set=None):
        """A scenario from a dict with the keys of a scenario file (docs/scenario.md).

        Relative paths in it (meshes, particle files) are relative to ``base_dir`` (default: the
        working folder). The dict goes to the loader as YAML text, one key per line, so an error's
        ``line`` counts lines of that text (``Scenario.text_of(d)``); its ``key`` is the key path.
        """
        base = os.path.abspath(os.fspath(base_dir) if base_dir is not None else os.getcwd())
        return cls(_clod.Scenario.load_text(cls.text_of(d), os.path.join(base, name),
                                            _overrides(set)))

    @staticmethod
    def text_of(d):
        """The YAML text that from_dict hands the loader."""
        return json.dumps(d, indent=1, default=_json_default, allow_nan=False)

    @property
    def source(self):
        """The file the scenario was read from (or the name a dict was given)."""
        return self._core.source

    @property
    def overrides(self):
        return list(self._core.overrides)

    @property
    def digest(self):
        """The scenario's digest, as in run.json."""
        return self._core.digest

    @property
    def duration(self):
        return self._core.duration

    @property
    def warnings(self):
        """What the loader warned about (``clod: warning:`` lines of ``clod run``)."""
        return list(self._core.warnings)

    @property
    def geometries(self):
        return list(self._core.geometries)

    @property
    def materials(self):
        return list(self._core.materials)

    @property
    def templates(self):
        return list(self._core.templates)

    def check(self):
        """What ``clod check`` prints, as a dict (engine/check_report.hpp computes both)."""
        return self._core.check()

    def __repr__(self):
        return "clod.Scenario(%r, digest=%s)" % (self.source, self.digest)


def _scenario(sc, set=None):
    if isinstance(sc, Scenario):
        if set:
            raise ValueError("give set= to Scenario.load, not with a loaded Scenario")
        return sc
    if isinstance(sc, dict):
        return Scenario.from_dict(sc, set=set)
    return Scenario.load(sc, set=set)


def _warn(lines):
    for w in lines:
        warnings.warn(w, ClodWarning, stacklevel=3)


def run(scenario, out=None, threads=None, progress=None, progress_every=1.0, set=None,
        restart=None, resume=False):
    """Runs a scenario to its duration into a results folder, as ``clod run`` does (the same
    set-up checks, folder lock, run driver and files), and returns :class:`clod.Results`.

    Args:
        scenario: a :class:`Scenario`, a scenario file or a dict.
        out: the results folder (default ``results/<scenario name>``).
        threads: OpenMP threads for this run (default: as set for the process).
        progress: a callable given a dict (step, steps, time, duration, fraction, wall_seconds,
            body_steps_per_second, eta_seconds) every ``progress_every`` s of wall time and once
            at the end; ``True`` prints the command line's progress line on stderr instead.
            If it raises, the run stops at the end of the step: a checkpoint is written, run.json
            says "interrupted", and the exception propagates.
        set: overrides when ``scenario`` is a file or a dict.
        restart: a checkpoint file to continue from (``--restart``).
        resume: continue ``out`` from its newest valid checkpoint (``--resume``).

    KeyboardInterrupt (Ctrl-C) stops the run the same way. The GIL is released while stepping.
    Raises :class:`clod.ScenarioError` for bad input (nothing written) and
    :class:`clod.RunAborted` when the blow-up checks stop the run.
    """
    sc = _scenario(scenario, set)
    if out is None:
        stem = os.path.splitext(os.path.basename(sc.source))[0] or "scenario"
        out = os.path.join("results", stem)
    out = os.fspath(out)
    call = progress if callable(progress) else None
    rep = _clod.run(sc._core, out, threads=_threads(threads), progress=call,
                    progress_every=float(progress_every), quiet=progress is not True,
                    restart=os.fspath(restart) if restart else "", resume=bool(resume),
                    command_line="python: clod.run(%r, out=%r)" % (sc.source, out))
    _warn(rep["warnings"])
    res = Results(out)
    res.report = rep
    return res


class Simulation:
    """A simulation stepped from Python: a user's own loop, reading the stores as numpy arrays
    and changing a mesh's motion between steps. No results folder is written (use
    :func:`clod.run` for that); ``checkpoint()``, ``write_final_csv()`` and ``write_vtu()`` write
    files on request.

    The arrays (``positions``, ``velocities``, ...) are read-only views of the engine's own
    struct-of-arrays stores, no copy: one row per body in the engine's current order, which
    changes when the engine re-sorts its bodies for locality (``ids`` gives each row's stable body
    id). A view is valid until the next ``step()``; copy it (``np.array(sim.positions)``) to keep
    it. ``load(name)`` returns copies.
    """

    def __init__(self, scenario, restart=None, out=None, set=None):
        """``restart``: a checkpoint to continue from. ``out``: where a KeyboardInterrupt during
        ``step()`` writes its checkpoint (``out/checkpoints/``); none is written without it."""
        self.scenario = _scenario(scenario, set)
        self._sim = _clod.Simulation(self.scenario._core, os.fspath(restart) if restart else "")
        self.out = os.fspath(out) if out is not None else None
        _warn(self.scenario.warnings)

    def step(self, n=1, threads=None):
        """Advances n steps with the GIL released. Python's signal handlers run between steps
        (every 50 ms of wall time): KeyboardInterrupt ends the call at the end of a step (with a
        checkpoint in ``out/checkpoints/`` when ``out`` was given) and propagates. Returns the
        steps done. Raises :class:`clod.RunAborted` when a body's speed shows a blow-up."""
        return self._sim.step(int(n), _threads(threads),
                              os.path.join(self.out, "") if self.out else "")

    def advance(self, seconds, threads=None):
        """Steps until ``seconds`` more of simulated time have passed (rounded to steps)."""
        return self.step(max(0, int(round(seconds / self.dt))), threads)

    def run(self, threads=None):
        """Steps to the scenario's duration."""
        return self.step(max(0, self.steps_total - self.step_count), threads)

    time = property(lambda self: self._sim.time, doc="s, simulated time now")
    step_count = property(lambda self: self._sim.step_count, doc="steps done")
    dt = property(lambda self: self._sim.dt, doc="s, the time step")
    steps_total = property(lambda self: self._sim.steps_total, doc="steps to the duration")
    body_count = property(lambda self: self._sim.body_count)
    sphere_count = property(lambda self: self._sim.sphere_count)
    geometries = property(lambda self: self._sim.geometries, doc="geometry names, in order")
    positions = property(lambda self: self._sim.positions,
                         doc="(bodies, 3) m, centres of mass (view)")
    velocities = property(lambda self: self._sim.velocities, doc="(bodies, 3) m/s (view)")
    angular_velocities = property(lambda self: self._sim.angular_velocities,
                                  doc="(bodies, 3) rad/s, world frame (view)")
    forces = property(lambda self: self._sim.forces,
                      doc="(bodies, 3) N, the contact force of the last step (view)")
    torques = property(lambda self: self._sim.torques,
                       doc="(bodies, 3) N m about the centre of mass, world frame (view)")
    orientations = property(lambda self: self._sim.orientations,
                            doc="(bodies, 4) quaternions w, x, y, z, body to world (view)")
    masses = property(lambda self: self._sim.masses, doc="(bodies,) kg (view)")
    scales = property(lambda self: self._sim.scales, doc="(bodies,) size factors (view)")
    ids = property(lambda self: self._sim.ids, doc="(bodies,) stable body ids (view)")
    template_indices = property(lambda self: self._sim.template_indices,
                                doc="(bodies,) template of each body (view)")
    sphere_positions = property(lambda self: self._sim.sphere_positions,
                                doc="(spheres, 3) m (view)")
    sphere_radii = property(lambda self: self._sim.sphere_radii, doc="(spheres,) m (view)")
    sphere_bodies = property(lambda self: self._sim.sphere_bodies,
                             doc="(spheres,) row of each sphere's body (view)")
    loads = property(lambda self: self._sim.loads,
                     doc="(geometries, 2, 3): force (N) and torque (N m) the particles exert on "
                         "each geometry, in the order of ``geometries`` (view)")

    def load(self, geometry):
        """Force (N) and torque (N m) on one geometry, as in timeseries.csv (copies)."""
        k = self.geometries.index(geometry)
        f, t = np.array(self._sim.loads[k])
        return {"force": f, "torque": t, "f": float(np.linalg.norm(f))}

    def mesh_vertices(self, geometry):
        """(vertices, 3) m, a mesh geometry's vertices now (view)."""
        return self._sim.mesh_vertices(geometry)

    def mesh_triangles(self, geometry):
        """(triangles, 3) vertex indices of a mesh geometry (view)."""
        return self._sim.mesh_triangles(geometry)

    def set_velocity(self, geometry, velocity):
        """From now on the mesh ``geometry`` translates at ``velocity`` (m/s, 3 values) instead of
        its scenario's translations; its position is continuous and a rotation goes on. The
        scenario file (and a checkpoint's later restart) keeps its own motion."""
        self._sim.set_velocity(geometry, [float(v) for v in velocity])

    def geometry_velocity(self, geometry):
        """m/s, the translation velocity of a geometry now."""
        return np.array(self._sim.geometry_velocity(geometry))

    def kinetic_energy(self):
        """J, translational plus rotational (as timeseries.csv)."""
        return self._sim.kinetic_energy()

    def contact_count(self):
        return self._sim.contact_count()

    def max_overlap(self):
        """m, the largest overlap of any contact."""
        return self._sim.max_overlap()

    def step_ratio(self):
        """dt x the largest contact frequency bound of any body, the time step check of
        docs/checkpoints.md ("Blow-ups"): a warning above 1.5, unstable from 2; 0 without contacts.
        Timeseries.csv's ``step_ratio``."""
        return self._sim.step_ratio()

    def audit_neighbors(self):
        """The neighbour lists checked by brute force against every touching sphere pair,
        sphere-primitive and sphere-triangle pair: a dict of counts (``touching_pairs``,
        ``missed_pairs``, ``touching_walls``, ``missed_walls``, ``touching_triangles``,
        ``missed_triangles``); any missed one is a bug. O(spheres^2): for debugging."""
        return self._sim.audit_neighbors()

    def checkpoint(self, path):
        """Writes a checkpoint (``clod run --restart`` and ``Simulation(restart=)`` read it);
        returns its size in bytes."""
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        return self._sim.checkpoint(os.fspath(path))

    def write_final_csv(self, path):
        """The state as final.csv (one row per body, docs/results.md)."""
        self._sim.write_final_csv(os.fspath(path))

    def write_vtu(self, path):
        """The particles as one VTK .vtu file (ParaView)."""
        self._sim.write_vtu(os.fspath(path))

    def __repr__(self):
        return "clod.Simulation(%r, t=%.6g s, step %d, %d bodies)" % (
            self.scenario.source, self.time, self.step_count, self.body_count)


class ResultDict(dict):
    """A dict read from a results file, with ``folder`` (where it came from) and ``results()``
    (the folder as :class:`clod.Results`)."""

    def __init__(self, d, folder):
        super().__init__(d)
        self.folder = folder

    def results(self):
        return Results(self.folder)


def experiment_names():
    """The virtual experiments, as ``clod experiment --help`` lists them."""
    return list(_clod.experiment_names())


def experiment_keys(name):
    """Every key of an experiment with its default, unit and meaning (``--keys``)."""
    return _clod.experiment_keys(name)


def experiment(name, profile="original", magnification=1000.0, opener=None, speed=None,
               replicate=1, out=None, cache=None, set=None, threads=None, quiet=True):
    """One virtual experiment of the study, as ``clod experiment NAME`` runs it (the same
    library function), and returns its experiment.json as a :class:`ResultDict` (``folder`` is
    the case's results folder). ``set``: experiment keys and scenario keys ({key: value})."""
    r = _clod.experiment(name, profile=profile, magnification=float(magnification),
                         opener=os.fspath(opener) if opener else "",
                         speed=float(speed) if speed is not None else 0.0,
                         replicate=int(replicate), out=os.fspath(out) if out else "",
                         cache=os.fspath(cache) if cache else "", sets=_overrides(set),
                         threads=_threads(threads), quiet=bool(quiet))
    with open(os.path.join(r["out"], "experiment.json")) as f:
        return ResultDict(json.load(f), r["out"])


def _executable():
    """The clod executable that runs a sweep's cases (each a child process)."""
    exe = os.environ.get("CLOD_EXECUTABLE")
    if not exe:
        try:
            from ._paths import CLOD_EXECUTABLE as exe  # written by the build or the install
        except ImportError:
            exe = None
    if not exe or not os.path.exists(exe):
        exe = shutil.which("clod")
    if not exe:
        raise FileNotFoundError("clod.sweep runs each case with the clod executable: none found "
                                "(set CLOD_EXECUTABLE)")
    return exe


def sweep(study, out=None, jobs=None, threads=None, cache=None, shard=None, dry_run=False,
          aggregate=False, quiet=True):
    """A study's matrix of experiments, as ``clod sweep STUDY.yaml`` runs it (the same library
    function: each case a ``clod experiment`` child process, resumable), and returns its
    summary.json as a :class:`ResultDict` (``folder``: the sweep folder). ``shard``: (K, N).
    A case that fails does not raise: summary.json lists it (``failed``)."""
    k, n = shard if shard else (0, 1)
    code, folder = _clod.sweep(os.fspath(study), out=os.fspath(out) if out else "",
                               cache=os.fspath(cache) if cache else "",
                               jobs=int(jobs) if jobs else 0, threads=_threads(threads),
                               shard_k=int(k), shard_n=int(n), dry_run=bool(dry_run),
                               aggregate_only=bool(aggregate), quiet=bool(quiet),
                               executable=_executable())
    path = os.path.join(folder, "summary.json")
    if dry_run or not os.path.exists(path):
        return ResultDict({"exit_code": code}, folder)
    with open(path) as f:
        d = ResultDict(json.load(f), folder)
    d.exit_code = code
    return d
