"""python/naobox/plot.py on a real run: the strike and fight plots, the contact
sheet (one row per strike), the same bytes twice, and its errors; and
`naobox plot RUN_DIR`, after which the folder is still naobox's own."""
import importlib.util
import json
import shutil
import struct
import subprocess
import sys

import pytest

from conftest import ROOT

pytest.importorskip("matplotlib")
pytest.importorskip("numpy")

SCRIPT = ROOT / "python" / "naobox" / "plot.py"

# Three strikes in 1.5 s: two blocked punches and a kick that misses (no contact).
SCENARIO = """\
name: plot-test
duration_s: 1.5
robots: {distance_m: 0.275, red: {pose: guard}, blue: {pose: guard}}
actions:
  - {at_s: 0.0, robot: red, punch: {limb: RArm, target: head, planner: straight, timing: bezier}}
  - {at_s: 0.5, robot: blue, punch: {limb: LArm, target: head, planner: straight, timing: bezier}}
  - {at_s: 1.0, robot: red, kick: {limb: RLeg, target: head}}
output: {frames: true, fps: 10, camera: side}
"""
FRAME_W, FRAME_H = 160, 120


def load_plot_module():
    spec = importlib.util.spec_from_file_location("naobox_plot_script", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def png_size(path):
    """(width, height) from a PNG's IHDR; fails unless the file is a PNG."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    assert data[12:16] == b"IHDR"
    assert data[-8:-4] == b"IEND", f"{path} is cut short"
    return struct.unpack(">II", data[16:24])


def plot(run_dir, *args):
    return subprocess.run([sys.executable, str(SCRIPT), str(run_dir), *map(str, args)],
                          capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, naobox_binary):
    base = tmp_path_factory.mktemp("plot")
    (base / "plot-test.yaml").write_text(SCENARIO)
    out = base / "run"
    subprocess.run([naobox_binary, "run", str(base / "plot-test.yaml"), "--out", str(out),
                    "--size", f"{FRAME_W}x{FRAME_H}", "--no-replay", "--no-plots", "-q"],
                   check=True, timeout=120)
    return out


@pytest.fixture(scope="module")
def plotted(run_dir, tmp_path_factory):
    into = tmp_path_factory.mktemp("plots")
    result = plot(run_dir, "--into", into)
    assert result.returncode == 0, result.stderr
    return into, result


def test_the_run_has_what_the_plots_need(run_dir):
    report = json.loads((run_dir / "report.json").read_text())
    assert [s["t_contact_s"] is not None for s in report["strikes"]] == [True, True, False]
    assert report["frames"]["count"] == 15


def test_plots_are_pngs_of_plausible_size(plotted):
    into, result = plotted
    names = ["plots/strike_01.png", "plots/strike_02.png", "plots/strike_03.png", "plots/fight.png",
             "contact_sheet.png"]
    assert result.stdout.splitlines() == [f"wrote {into / n}" for n in names]
    assert sorted(p.name for p in (into / "plots").iterdir()) == ["fight.png", "strike_01.png", "strike_02.png",
                                                                   "strike_03.png"]
    for name in names:
        path = into / name
        width, height = png_size(path)
        assert 400 <= width <= 4000 and 300 <= height <= 4000, (name, width, height)
        assert 10_000 < path.stat().st_size < 3_000_000, (name, path.stat().st_size)
    assert png_size(into / "plots" / "strike_01.png") == (840, 720)
    assert png_size(into / "plots" / "fight.png") == (1000, 620)


def test_contact_sheet_has_one_row_per_strike(plotted):
    into, _ = plotted
    module = load_plot_module()
    tile_w, tile_h = module.tile_size(FRAME_W, FRAME_H)
    assert (tile_w, tile_h) == (FRAME_W, FRAME_H)  # 160 px frames are taken as they are
    width, height = png_size(into / "contact_sheet.png")
    assert (width, height) == module.sheet_size(tile_w, tile_h, 3)
    row_h = module.sheet_size(tile_w, tile_h, 1)[1] - module.sheet_size(tile_w, tile_h, 0)[1]
    assert row_h > tile_h
    assert (height - module.SHEET_TITLE_H) / row_h == 3
    assert width == module.SHEET_MARGIN + module.SHEET_COLUMNS * (tile_w + module.SHEET_MARGIN)


def test_the_same_run_gives_the_same_bytes_and_replaces_earlier_plots(run_dir, plotted, tmp_path):
    into, _ = plotted
    (tmp_path / "plots").mkdir()
    (tmp_path / "plots" / "strike_07.png").write_bytes(b"an earlier run's")
    assert plot(run_dir, "--into", tmp_path).returncode == 0
    assert not (tmp_path / "plots" / "strike_07.png").exists()
    for path in sorted(into.rglob("*.png")):
        assert (tmp_path / path.relative_to(into)).read_bytes() == path.read_bytes(), path


def test_without_frames_there_is_no_contact_sheet(run_dir, tmp_path):
    report = json.loads((run_dir / "report.json").read_text())
    report["frames"] = None
    (tmp_path / "report.json").write_text(json.dumps(report))
    shutil.copy(run_dir / "timeseries.csv", tmp_path)
    result = plot(tmp_path)
    assert result.returncode == 0, result.stderr
    assert "no contact sheet" in result.stderr
    assert not (tmp_path / "contact_sheet.png").exists()
    assert (tmp_path / "plots" / "fight.png").exists()


def test_a_missing_report_is_exit_2_naming_it(tmp_path):
    result = plot(tmp_path)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and str(tmp_path / "report.json") in result.stderr, result.stderr
    assert not (tmp_path / "plots").exists()


@pytest.mark.parametrize("text, why", [
    ('{"scenario": ', ":1:14: not valid JSON"),
    ("[1, 2]", "not a naobox report"),
])
def test_a_malformed_report_is_exit_2_naming_it(tmp_path, text, why):
    (tmp_path / "report.json").write_text(text)
    result = plot(tmp_path)
    assert result.returncode == 2
    assert f"{tmp_path / 'report.json'}" in result.stderr and why in result.stderr, result.stderr


def test_a_malformed_field_is_exit_2_naming_it(run_dir, tmp_path):
    report = json.loads((run_dir / "report.json").read_text())
    report["strikes"][1]["t_contact_s"] = "soon"
    (tmp_path / "report.json").write_text(json.dumps(report))
    result = plot(tmp_path)
    assert result.returncode == 2
    assert "strikes[1].t_contact_s must be a number, not str" in result.stderr, result.stderr


def test_a_malformed_timeseries_is_exit_2_naming_it(run_dir, tmp_path):
    shutil.copy(run_dir / "report.json", tmp_path)
    (tmp_path / "timeseries.csv").write_text("t_s,red_torso_height_m\n0.001,0.3\n")
    result = plot(tmp_path)
    assert result.returncode == 2
    assert f"{tmp_path / 'timeseries.csv'}:1: no column contact_impulse_n_s" in result.stderr, result.stderr


def test_naobox_plot_writes_into_the_run_and_a_later_run_takes_the_folder(tmp_path, naobox_binary):
    # A short run without frames: one strike, plots but no contact sheet.
    short = SCENARIO.replace("duration_s: 1.5", "duration_s: 0.3").replace("frames: true", "frames: false")
    (tmp_path / "short.yaml").write_text("\n".join(line for line in short.splitlines() if "at_s: 0.0" in line
                                                   or "at_s:" not in line) + "\n")
    out = tmp_path / "out"
    run = [naobox_binary, "run", str(tmp_path / "short.yaml"), "--out", str(out), "--no-replay", "--no-plots",
           "-q"]
    subprocess.run(run, check=True, timeout=120)
    result = subprocess.run([naobox_binary, "plot", str(out)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout == (f"plots: wrote {out / 'plots'}/ (strike_01.png, fight.png); "
                             "the run has no frames: no contact sheet\n")
    assert png_size(out / "plots" / "strike_01.png") == (840, 720)
    # The folder's marker lists what `naobox plot` wrote: the next run removes it, and is not refused.
    again = subprocess.run(run, capture_output=True, text=True, timeout=120)
    assert again.returncode == 0, again.stderr
    assert not (out / "plots").exists()

    missing = subprocess.run([naobox_binary, "plot", str(tmp_path / "nowhere")], capture_output=True, text=True)
    assert missing.returncode == 2
    assert missing.stderr == f"naobox plot: error: {tmp_path / 'nowhere'}: not found\n"
