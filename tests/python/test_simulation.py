"""clod.Simulation: stepping from Python gives the bits of `clod run`, the stores are numpy views
without copies, a mesh's motion changes between steps with a continuous position, the GIL is
released while stepping, and KeyboardInterrupt ends a step() at a step with a checkpoint."""
import os
import signal
import threading

import numpy as np
import pytest

import clod
from conftest import count_beside, read_bytes, scenario

PRESS = scenario("press.yaml")


def test_stepping_gives_the_bits_of_clod_run(cli, work):
    ref = os.path.join(work, "cli")
    p = cli("run", PRESS, "--out", ref, "--quiet")
    assert p.returncode == 0, p.stderr
    sim = clod.Simulation(PRESS)
    assert sim.steps_total == 7300
    while sim.step_count < sim.steps_total:  # in uneven pieces: a step is a step
        sim.step(min(997, sim.steps_total - sim.step_count))
    mine = os.path.join(work, "final.csv")
    sim.write_final_csv(mine)
    assert read_bytes(mine) == read_bytes(os.path.join(ref, "final.csv"))
    # the plate's load is the last timeseries row's
    last = clod.Results(ref, pandas=False).timeseries[-1]
    load = sim.load("plate")
    assert load["force"][2] == pytest.approx(last["plate.fz"], rel=1e-8, abs=1e-12)
    # and the step check is the timeseries' (written to 4 digits)
    assert 0.0 < sim.step_ratio() < 2.0
    assert sim.step_ratio() == pytest.approx(last["step_ratio"], rel=1e-3)


def test_arrays_are_views_of_the_stores():
    sim = clod.Simulation(PRESS)
    sim.step(10)
    x = sim.positions
    assert x.shape == (sim.body_count, 3) and x.dtype == np.float64
    assert not x.flags.writeable and not x.flags.owndata
    assert np.shares_memory(x, sim.positions)  # no copy: the same memory each time
    assert sim.velocities.shape == sim.forces.shape == sim.angular_velocities.shape == x.shape
    assert sim.orientations.shape == (sim.body_count, 4)
    assert sim.ids.dtype == np.int64 and sorted(sim.ids) == list(range(1, 251))
    assert sim.masses.shape == (sim.body_count,)
    assert sim.sphere_radii.shape == (sim.sphere_count,) and np.all(sim.sphere_radii == 0.002)
    assert sim.loads.shape == (3, 2, 3)
    before = np.array(x)
    sim.step(5)
    # the view shows the state now (one-sphere bodies move under gravity)
    assert not np.array_equal(before, sim.positions)
    # kinetic energy from the views, against the engine's (translational + rotational)
    sim.step(200)
    v, w, m = sim.velocities, sim.angular_velocities, sim.masses
    r = 0.002
    ke = 0.5 * np.sum(m * np.sum(v * v, axis=1)) + 0.5 * np.sum(0.4 * m * r * r * np.sum(w * w, axis=1))
    assert ke == pytest.approx(sim.kinetic_energy(), rel=1e-12)


def test_changing_a_mesh_motion_between_steps():
    sim = clod.Simulation(PRESS, set={"simulation.duration": 0.03})
    sim.step(800)  # the plate moves down from t = 0.005 at 0.5 m/s
    z0 = sim.mesh_vertices("plate")[:, 2].copy()
    assert z0 == pytest.approx(0.045 - 0.5 * (sim.time - 0.005), abs=1e-12)
    t0 = sim.time
    sim.set_velocity("plate", [0.0, 0.0, 0.1])  # a controller lifts it
    assert np.array_equal(sim.mesh_vertices("plate")[:, 2], z0)  # no jump
    sim.step(300)
    z1 = sim.mesh_vertices("plate")[:, 2]
    assert z1 == pytest.approx(z0 + 0.1 * (sim.time - t0), abs=1e-12)
    assert sim.geometry_velocity("plate") == pytest.approx([0, 0, 0.1])
    sim.set_velocity("plate", [0.0, 0.0, 0.0])
    sim.step(100)
    assert np.array_equal(sim.mesh_vertices("plate")[:, 2], z1)
    with pytest.raises(KeyError):
        sim.set_velocity("nothing", [0, 0, 0])
    with pytest.raises(ValueError):
        sim.set_velocity("bin", [0, 0, 1])  # an analytic wall does not move


def test_gil_is_released_while_stepping():
    sim = clod.Simulation(PRESS, set={"simulation.duration": 1.0})
    sim.step(5000)  # fill the box first: later steps are the slow ones
    _, during = count_beside(lambda: sim.step(20000))
    # held for the whole call, the GIL would stop the thread; 1000 is a floor under load
    assert during > 1000, during


def test_keyboard_interrupt_ends_step_with_a_checkpoint(work):
    sim = clod.Simulation(PRESS, out=work, set={"simulation.duration": 20.0})
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.step(2_000_000)  # minutes if not stopped
    timer.join()
    done = sim.step_count
    assert 0 < done < 2_000_000
    path = os.path.join(work, "checkpoints", "checkpoint_%06d.clod" % done)
    assert os.path.exists(path)
    # the checkpoint holds that step's state: a restart and the interrupted object agree
    again = clod.Simulation(PRESS, restart=path, set={"simulation.duration": 20.0})
    assert again.step_count == done
    sim.step(50)
    again.step(50)
    assert np.array_equal(np.array(sim.positions), np.array(again.positions))
