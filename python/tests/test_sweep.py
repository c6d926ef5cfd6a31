"""naobox.sweep: grid handling, and a 4-point sweep on a 2-worker LocalCluster
equal to the 4 runs made one by one."""
import os
import subprocess
import sys

import pandas as pd
import pytest
import yaml

import naobox
from naobox import sweep as sweep_module
from conftest import shortened

STEP = "actions[0].step_strike.step_m"


def test_paths_and_points():
    assert sweep_module.parse_path("actions[1].step_strike.step_m") == ["actions", 1, "step_strike", "step_m"]
    assert sweep_module.parse_path("robots.distance_m") == ["robots", "distance_m"]
    for bad in ("", ".a", "a..b", "a[x]", "[0]", "a."):
        with pytest.raises(ValueError):
            sweep_module.parse_path(bad)
    doc = {"actions": [{"punch": {}}], "robots": {}}
    sweep_module.set_field(doc, "actions[0].punch.limb", "LArm")
    sweep_module.set_field(doc, "physics.step_s", 0.0005)  # a missing section is created
    assert doc == {"actions": [{"punch": {"limb": "LArm"}}], "robots": {}, "physics": {"step_s": 0.0005}}
    with pytest.raises(ValueError):
        sweep_module.set_field(doc, "actions[3].punch.limb", "LArm")
    with pytest.raises(ValueError):
        sweep_module.set_field(doc, "robots[0]", 1)
    assert sweep_module.grid_points({"a": [1, 2], "b": [3, 4]}) == [
        {"a": 1, "b": 3}, {"a": 1, "b": 4}, {"a": 2, "b": 3}, {"a": 2, "b": 4}]


def test_bad_value_raises_before_running(root):
    with pytest.raises(TypeError):
        naobox.sweep(naobox.load(root / "scenarios" / "step_strike.yaml"), {STEP: [0.02]})
    with pytest.raises(naobox.InputError) as e:
        naobox.sweep(str(root / "scenarios" / "step_strike.yaml"), {STEP: [0.5]})
    assert e.value.field == STEP


def test_sweep_equals_single_runs(root, tmp_path):
    # The blow lands at 1.61 s; 1.7 s of simulation keeps the test short.
    base = tmp_path / "step_strike.yaml"
    base.write_text(shortened(root / "scenarios" / "step_strike.yaml", 1.7))
    grid = {"robots.distance_m": [0.29, 0.30], STEP: [0.02, 0.04]}
    csv = tmp_path / "sweep.csv"
    df = naobox.sweep(str(base), grid, csv=str(csv))
    assert len(df) == 4
    assert list(df.columns[:2]) == ["robots.distance_m", STEP]
    assert list(zip(df["robots.distance_m"], df[STEP])) == [(0.29, 0.02), (0.29, 0.04), (0.30, 0.02), (0.30, 0.04)]
    for row in df.itertuples(index=False):
        point = {"robots.distance_m": row[0], STEP: row[1]}
        single = naobox.run_json(naobox.parse(sweep_module.point_yaml(base.read_text(), point), str(base)))
        assert row.report_json == single
    # The unchanged point is the base scenario itself.
    assert df["report_json"][1] == naobox.run_json(base)
    assert (df["status"] == "ok").all()
    assert df["strike0_kind"].tolist() == ["step_strike"] * 4
    assert df["strike0_contact"].all()
    assert (df["strike0_impact_impulse_n_s"] > 0).all()
    assert not df["anyone_fell"].any()
    assert df["report_sha256"].nunique() == 4
    back = pd.read_csv(csv)
    assert back["report_json"].tolist() == df["report_json"].tolist()


def test_command_line_help():
    env = dict(os.environ)
    out = subprocess.run([sys.executable, "-m", "naobox.sweep", "--help"], env=env, check=True,
                         capture_output=True, text=True)
    assert "--set FIELD=V1,V2" in out.stdout and "--csv" in out.stdout and "--scheduler" in out.stdout
    assert not out.stderr


def test_command_line_rejects_bad_set(root):
    out = subprocess.run([sys.executable, "-m", "naobox.sweep", str(root / "scenarios" / "step_strike.yaml"),
                          "--set", "actions[0].step_strike.step_m"], capture_output=True, text=True)
    assert out.returncode == 2 and "FIELD=V1,V2" in out.stderr
    out = subprocess.run([sys.executable, "-m", "naobox.sweep", str(root / "scenarios" / "step_strike.yaml"),
                          "--set", STEP + "=0.5"], capture_output=True, text=True)
    assert out.returncode == 2 and STEP in out.stderr and "step_strike.yaml:" in out.stderr


def test_point_yaml_round_trips(root):
    text = (root / "scenarios" / "default.yaml").read_text()
    assert yaml.safe_load(sweep_module.point_yaml(text, {})) == yaml.safe_load(text)
