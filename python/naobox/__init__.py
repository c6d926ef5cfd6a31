"""naobox: two Nao humanoid robots boxing in a Bullet physics world, from Python.

Scenarios are the YAML files of docs/scenarios.md; a run's report is the
report.json of docs/report.md, as a dict. docs/python.md has the guide.

    >>> import naobox
    >>> sc = naobox.load("scenarios/step_strike.yaml")
    >>> sc.duration_s = 1.0                    # shorten the run
    >>> report = naobox.run(sc)                # what `naobox run` writes, as a dict
    >>> report["strikes"][0]["impact_impulse_kg_m_s"]

    >>> sim = naobox.Simulation(sc)            # step by step
    >>> sim.run_until(0.5)
    >>> sim.robot_state("red")["q"]            # numpy array, rad
    >>> state = sim.snapshot(); sim.step(100); sim.restore(state)

    >>> naobox.sweep("scenarios/step_strike.yaml",
    ...              {"actions[0].step_strike.step_m": [0.0, 0.02, 0.04]})  # pandas.DataFrame

Bad input raises naobox.InputError (a ValueError) with the located message
"file:line:col: error: field: reason" and the attributes file, line, column,
field and reason. A physics blow-up while stepping raises RuntimeError (and the
report then says "failed"); other errors of the C++ core are RuntimeError.
"""

import json as _json
import os as _os

# Installed under <prefix>/lib/python3/dist-packages/naobox: the data is in
# <prefix>/share/naobox, wherever the prefix is (NAOBOX_DATA_DIR still wins).
_installed_data = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), "..", "..", "..", "..",
                                                  "share", "naobox"))
if not _os.environ.get("NAOBOX_DATA_DIR") and _os.path.isfile(
        _os.path.join(_installed_data, "robots", "nao", "nao.urdf")):
    _os.environ["NAOBOX_DATA_DIR"] = _installed_data

from . import _naobox
from ._naobox import InputError, Scenario, SimulationState

__all__ = ["InputError", "Scenario", "Simulation", "SimulationState", "load", "parse", "scenario",
           "run", "run_json", "sweep", "project_dir", "ROBOTS"]

__version__ = "0.1.0"

# The robots by index: 0 red (at the origin, facing +x), 1 blue (facing -x).
ROBOTS = ("red", "blue")


def project_dir():
    """The folder with the bundled models and scenarios (docs/library.md says how it is found)."""
    return str(_naobox.project_dir())


def load(path):
    """Reads and validates a scenario file (docs/scenarios.md); returns a Scenario.

    Raises InputError, located in the file, for anything wrong with it (syntax,
    keys, types, ranges, names, a robot model that cannot be loaded).
    """
    return _naobox.load_scenario(_os.fspath(path))


def parse(yaml_text, file="<string>"):
    """Validates scenario YAML given as text; returns a Scenario.

    `file` names the text in error messages and anchors relative paths (the
    robots' urdf fields resolve against its folder, then the project's).
    """
    if not isinstance(yaml_text, str):
        raise TypeError("parse: yaml_text must be a str")
    return _naobox.parse_scenario(yaml_text, _os.fspath(file))


def scenario(obj):
    """A Scenario from a Scenario (a copy), a path, YAML text, or a dict of the
    file's fields ({"name": "x", "robots": {"distance_m": 0.3}}; errors then
    name the file "<dict>").

    A str is YAML text when it holds a line break or is not the name of an
    existing file (and does not end in .yaml/.yml); otherwise a path.
    """
    if isinstance(obj, Scenario):
        return obj.copy()
    if isinstance(obj, dict):
        return parse(_json.dumps(obj), file="<dict>")  # JSON is YAML
    if isinstance(obj, _os.PathLike):
        return load(obj)
    if isinstance(obj, str):
        if "\n" not in obj and (_os.path.isfile(obj) or obj.endswith((".yaml", ".yml"))):
            return load(obj)
        return parse(obj)
    raise TypeError("expected a naobox.Scenario, a path, YAML text or a dict, got " + type(obj).__name__)


def run_json(scenario_or_path_or_yaml):
    """Runs a fight to its end; returns its report.json text.

    The same bytes as the report.json that `naobox run SCENARIO --no-frames`
    writes (no files are written here). A physics blow-up ends the run early:
    the report's status is then "failed" and its error says why.
    """
    sc = scenario_or_path_or_yaml if isinstance(scenario_or_path_or_yaml, Scenario) else scenario(
        scenario_or_path_or_yaml)
    return _naobox.run_json(sc)


def run(scenario_or_path_or_yaml):
    """Runs a fight to its end; returns its report (docs/report.md) as a dict.

    Accepts a Scenario, a path to a scenario file, or scenario YAML text.
    Check report["status"] first: "ok", or "failed" with report["error"].
    """
    return _json.loads(run_json(scenario_or_path_or_yaml))


class Simulation:
    """A fight stepped from Python.

        sim = naobox.Simulation(naobox.load("scenarios/guard.yaml"))
        sim.run_until(0.5)                  # or sim.step(100)
        red = sim.robot_state("red")        # q, qdot, base pose, ... (numpy)
        sim.report()                        # the report so far, as a dict

    The actions of the scenario are dispatched at their times as the
    simulation passes them. Stepping releases the GIL: several simulations
    may run on several threads (but use one simulation from one thread at a
    time).
    """

    def __init__(self, scenario_or_path_or_yaml):
        self._scenario = scenario(scenario_or_path_or_yaml)
        self._sim = _naobox.Simulation(self._scenario)

    # --- stepping -----------------------------------------------------------------
    def step(self, n=1):
        """Advances up to n physics steps (never past the scenario's end); returns
        how many were taken. A physics blow-up raises RuntimeError; the
        simulation then refuses to go on and report() says "failed"."""
        return self._sim.step(int(n))

    def run_until(self, t):
        """Steps until the simulated time reaches t seconds (or the end); returns the steps taken."""
        return self._sim.run_until(float(t))

    def run_to_end(self):
        """Steps to the scenario's end; returns True, or False when the physics blew up
        (no exception: the report says why)."""
        return self._sim.run_to_end()

    @property
    def time(self):
        """Simulated time, s."""
        return self._sim.time

    @property
    def steps(self):
        """Physics steps taken."""
        return self._sim.steps

    @property
    def done(self):
        """True once the scenario's duration is reached."""
        return self._sim.done

    @property
    def error(self):
        """Why the run stopped (a physics blow-up), or None."""
        return self._sim.error

    @property
    def scenario(self):
        """The Scenario this simulation runs (a copy)."""
        return self._scenario.copy()

    @property
    def step_s(self):
        """The physics step, s."""
        return self._scenario.step_s

    # --- state --------------------------------------------------------------------
    @staticmethod
    def _robot(robot):
        if isinstance(robot, str):
            robot = robot.lower()
        return robot

    def robot_state(self, robot):
        """One robot's state after the last step, robot 0/"red" or 1/"blue": a dict of
        q, qdot (rad, rad/s, in joint_names order), qdot_command, tau_drive (the
        servo's speed target and the drive torque of the last step), base_position,
        base_rotation (3x3), base_quaternion_wxyz, base_velocity,
        base_angular_velocity (the torso link frame, world), link_positions
        (num_links x 3, link_names order), fell and fell_at_s."""
        return self._sim.robot_state(self._robot(robot))

    def joint_names(self, robot=0):
        """The robot model's degrees of freedom (revolute joints), in the order of q."""
        return self._sim.joint_names(self._robot(robot))

    def link_names(self, robot=0):
        """The robot model's links, in the order of link_positions."""
        return self._sim.link_names(self._robot(robot))

    def contacts(self, floor=False, as_array=False):
        """The contact points of the last step between the robots (and props; with
        floor=True those with the floor too): a list of dicts with a, b (body
        names, "red/r_hand"), point, normal (from b towards a), distance_m,
        normal_impulse_n_s, impulse_on_a. With as_array=True a numpy array of
        rows [px, py, pz, nx, ny, nz, distance_m, normal_impulse_n_s, ix, iy, iz]."""
        points = self._sim.contacts(bool(floor))
        if not as_array:
            return points
        import numpy as np
        rows = [list(c["point"]) + list(c["normal"]) + [c["distance_m"], c["normal_impulse_n_s"]] +
                list(c["impulse_on_a"]) for c in points]
        return np.array(rows, dtype=float).reshape(len(rows), 11)

    @property
    def step_contact_impulse(self):
        """Sum of the robot-robot (and robot-prop) impulse magnitudes of the last step, N s."""
        return self._sim.step_contact_impulse

    # --- commands -------------------------------------------------------------------
    def command(self, robot, action=None, **kinds):
        """Starts an action now for robot ("red", "blue", 0 or 1), as if the scenario
        had it at this time: a pose, or a strike planned from the current state and
        measured like the scenario's (it appears in strikes()). The action is what an
        entry of the scenario's actions list holds, without at_s and robot, as a dict,
        YAML text, or keywords:

            sim.command("red", pose="guard")
            sim.command("red", joints_deg={"RShoulderPitch": 40})
            sim.command("red", punch={"limb": "RArm", "planner": "potential_field"})
            sim.command("blue", {"step_strike": {"step_m": 0.03}})

        Bad values raise InputError naming the field (file "<command>")."""
        if action is None:
            action = kinds
        elif kinds:
            raise TypeError("command: give the action as one dict or as keywords, not both")
        if isinstance(action, dict):
            action = _json.dumps(action)  # JSON is YAML
        if not isinstance(action, str):
            raise TypeError("command: action must be a dict or YAML text")
        self._sim.command(robot, action)

    # --- snapshots ------------------------------------------------------------------
    def snapshot(self):
        """The whole state now, as a SimulationState: restoring it repeats, bit for bit,
        what followed (docs/measurements.md)."""
        return self._sim.snapshot()

    def restore(self, state):
        """Back to a SimulationState taken from this simulation (ValueError for another's)."""
        self._sim.restore(state)

    # --- the report -----------------------------------------------------------------
    def report_json(self):
        """report.json's text for the run so far (docs/report.md)."""
        return self._sim.report_json()

    def report(self):
        """The report for the run so far, as a dict."""
        return _json.loads(self._sim.report_json())

    def strikes(self):
        """The strikes (punches, step-and-strikes, kicks) started so far: the report's
        strikes[] entries."""
        return self.report()["strikes"]

    def hits(self):
        """Every contact run between the robots so far: the report's hits[] entries."""
        return self.report()["hits"]

    def __repr__(self):
        return "<naobox.Simulation '%s' t=%.4f s of %g s>" % (self._scenario.name, self.time,
                                                           self._scenario.duration_s)


def __getattr__(name):
    # naobox.sweep, imported on first use (it needs dask and pandas): the
    # module is callable, naobox.sweep(...) is naobox.sweep.sweep(...).
    if name == "sweep":
        import importlib
        return importlib.import_module(__name__ + ".sweep")
    raise AttributeError("module 'naobox' has no attribute " + repr(name))
