"""The Python module: import, runs equal to the C++ tool's, snapshots, errors."""
import json
import subprocess

import numpy as np
import pytest

import naobox
from conftest import shortened

# guard.yaml's straight punch (at 0.2 s) meets blue's guard at about 0.45 s.
GUARD_S = 0.6


@pytest.fixture(scope="module")
def guard_text(root):
    return shortened(root / "scenarios" / "guard.yaml", GUARD_S)


def test_import():
    assert issubclass(naobox.InputError, ValueError)
    assert naobox.InputError.__module__ == "naobox"
    assert callable(naobox.sweep)
    assert naobox.ROBOTS == ("red", "blue")
    assert (naobox.project_dir() + "/scenarios")


def test_scenario_properties(root):
    sc = naobox.load(root / "scenarios" / "step_strike.yaml")
    assert sc.name == "step-strike"
    assert sc.duration_s == 4.5
    assert sc.distance_m == 0.29
    assert sc.step_s == 0.001
    assert sc.actions == [{"at_s": 0.2, "robot": "red", "kind": "step_strike"}]
    assert sc.robots["red"]["pose"] == "guard"
    copy = sc.copy()
    copy.duration_s = 0.5
    assert (copy.duration_s, sc.duration_s) == (0.5, 4.5)
    with pytest.raises(naobox.InputError) as e:
        copy.duration_s = 0.0
    assert e.value.field == "duration_s"


def test_run_equals_the_cli_report(tmp_path, guard_text, naobox_binary):
    scenario_file = tmp_path / "guard.yaml"
    scenario_file.write_text(guard_text)
    out = tmp_path / "out"
    subprocess.run([naobox_binary, "run", str(scenario_file), "--out", str(out), "--no-frames", "-q"],
                   check=True)
    cli = (out / "report.json").read_text()
    # The same bytes, whichever way the scenario is given.
    assert naobox.run_json(scenario_file) == cli
    assert naobox.run_json(naobox.parse(guard_text, file=str(scenario_file))) == cli
    report = naobox.run(str(scenario_file))
    assert report == json.loads(cli)
    assert report["status"] == "ok"
    assert report["strikes"][0]["struck_link"] is not None
    assert report["strikes"][0]["impact_impulse_kg_m_s"] > 0.0


def test_simulation_steps_like_run(guard_text):
    sim = naobox.Simulation(guard_text)
    assert sim.step() == 1 and sim.steps == 1
    sim.run_until(0.3)
    assert sim.time == pytest.approx(0.3)
    names = sim.joint_names("red")
    state = sim.robot_state("red")
    assert len(names) == state["q"].shape[0] == state["qdot"].shape[0] > 20
    assert "RShoulderPitch" in names
    assert state["base_position"].shape == (3,) and state["base_rotation"].shape == (3, 3)
    assert state["link_positions"].shape == (len(sim.link_names(0)), 3)
    assert 0.2 < state["base_position"][2] < 0.5  # the torso's height
    assert sim.robot_state(1)["base_position"][0] == pytest.approx(0.275, abs=0.01)
    with pytest.raises(ValueError):
        sim.robot_state("green")
    assert sim.run_to_end() and sim.done
    assert sim.step(10) == 0  # never past the end
    assert sim.report_json() == naobox.run_json(guard_text)
    assert sim.strikes() == sim.report()["strikes"]
    assert isinstance(sim.contacts(floor=True), list)
    assert sim.contacts(floor=True, as_array=True).shape[1] == 11


def test_snapshot_restore_repeats_the_run(guard_text):
    sim = naobox.Simulation(guard_text)
    sim.run_until(0.35)
    state = sim.snapshot()
    assert state.time == pytest.approx(0.35)
    sim.step(150)  # through the blow
    first = [sim.robot_state(r) for r in (0, 1)], sim.report_json()
    sim.restore(state)
    assert sim.time == state.time
    assert sim.snapshot().hash == state.hash
    sim.step(150)
    second = [sim.robot_state(r) for r in (0, 1)], sim.report_json()
    for a, b in zip(first[0], second[0]):
        for key in ("q", "qdot", "base_position", "base_velocity", "link_positions"):
            np.testing.assert_array_equal(a[key], b[key])
    assert first[1] == second[1]
    other = naobox.Simulation(guard_text)
    with pytest.raises(ValueError):
        other.restore(state)


def test_bad_yaml_is_a_located_input_error():
    text = "name: bad\nduration_s: 2.0\nrobots:\n  distance_m: 9.0\n"
    with pytest.raises(naobox.InputError) as e:
        naobox.parse(text, file="bad.yaml")
    err = e.value
    assert (err.file, err.line, err.field) == ("bad.yaml", 4, "robots.distance_m")
    assert err.column > 0
    assert str(err) == "bad.yaml:4:%d: error: robots.distance_m: %s" % (err.column, err.reason)
    assert "9" in err.reason

    with pytest.raises(naobox.InputError) as e:
        naobox.run("name: bad\nactions:\n  - {at_s: 0.1, robot: red, punch: {limb: RArm, target: nose}}\n")
    assert e.value.line == 3 and e.value.field.startswith("actions[0].punch.target")

    with pytest.raises(naobox.InputError) as e:
        naobox.parse("name: x\nduration_s: [1\n", file="syntax.yaml")
    assert e.value.file == "syntax.yaml" and e.value.line >= 2

    # Out of reach from the start: found when the fight is set up.
    with pytest.raises(naobox.InputError) as e:
        naobox.run("name: far\nduration_s: 0.5\nrobots: {distance_m: 1.0}\nactions:\n"
                   "  - {at_s: 0.1, robot: red, punch: {limb: RArm, target: head}}\n")
    assert (e.value.file, e.value.line, e.value.field) == ("<string>", 5, "actions[0].punch")
    assert "reach" in e.value.reason and str(e.value).startswith("<string>:5:%d: error: actions[0].punch: " % e.value.column)

    with pytest.raises(naobox.InputError):
        naobox.load("/nonexistent/fight.yaml")
    with pytest.raises(TypeError):
        naobox.run(42)


def test_stepping_releases_the_gil(guard_text):
    import threading
    sc = naobox.parse(guard_text)
    sc.duration_s = 0.3
    thread = threading.Thread(target=naobox.run, args=(sc,))
    ticks = 0
    thread.start()
    while thread.is_alive():  # runs only while the fight does not hold the GIL
        ticks += 1
    thread.join()
    assert ticks > 1000


def test_a_commanded_punch_is_the_scenarios_punch(root):
    """Commanded at 0.3 s, the Table I potential-field punch is measured exactly
    as the same punch written in the file at 0.3 s."""
    text = (root / "scenarios" / "table1" / "bezier_potential_field.yaml").read_text()
    text = text.replace("duration_s: 1.5", "duration_s: 1.0").replace("at_s: 0.0", "at_s: 0.3")
    scheduled = naobox.Simulation(naobox.parse(text, file="t.yaml"))
    scheduled.run_to_end()
    head, _, _ = text.partition("actions:")
    sim = naobox.Simulation(naobox.parse(head, file="t.yaml"))
    sim.run_until(0.3)
    sim.command("red", punch={"limb": "RArm", "target": "head", "planner": "potential_field"})
    sim.run_to_end()
    want, got = scheduled.report(), sim.report()
    assert len(got["strikes"]) == 1 and got["strikes"][0]["result"] == "hit"
    for report in (want, got):
        for s in report["strikes"]:
            s.pop("at_s")
    assert got == want
    with pytest.raises(naobox.InputError) as e:
        sim.command("red", punch={"limb": "RArmm"})
    assert e.value.file == "<command>" and e.value.field == "command.punch.limb"
    assert "did you mean 'RArm'" in e.value.reason


def test_a_scenario_from_a_dict(root):
    sc = naobox.scenario({"name": "from-dict", "duration_s": 0.2, "robots": {"distance_m": 0.3}})
    assert (sc.name, sc.duration_s, sc.distance_m) == ("from-dict", 0.2, 0.3)
    assert naobox.run({"name": "from-dict", "duration_s": 0.05})["status"] == "ok"
    with pytest.raises(naobox.InputError) as e:
        naobox.scenario({"name": "x", "robots": {"distance_m": 9}})
    assert (e.value.file, e.value.field) == ("<dict>", "robots.distance_m")
