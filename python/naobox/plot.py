#!/usr/bin/env python3
"""Plots and a contact sheet for one naobox run (docs/plots.md).

    python3 plot.py RUN_DIR [--into DIR] [--fps N]

reads RUN_DIR/report.json, RUN_DIR/timeseries.csv and RUN_DIR/frames/ and writes

    DIR/plots/strike_01.png ...  one per entry of report.json's strikes[], in order
    DIR/plots/fight.png          both torso heights over the fight, the strikes marked
    DIR/contact_sheet.png        frames around each strike, one row per strike (with frames)

DIR defaults to RUN_DIR. Self-contained: the standard library, numpy and
matplotlib (Agg) only, not the compiled naobox module. Each file written is
printed on stdout as "wrote PATH"; notes go to stderr. Exit status: 0 done
(also when there are no frames, hence no contact sheet), 1 a file could not be
written, 2 a missing or malformed run folder (one message naming the file),
3 numpy or matplotlib cannot be imported (apt-get install python3-matplotlib).
"""

import argparse
import io
import json
import math
import os
import re
import sys
import warnings

EXIT_OK, EXIT_WRITE_FAILED, EXIT_BAD_INPUT, EXIT_NO_MATPLOTLIB = 0, 1, 2, 3

ROBOTS = ("red", "blue")
COLOURS = {"red": "#c62828", "blue": "#1f5fbf"}
IMPACT_COLOUR = "#f39c12"
PUSH_COLOUR = "#5dade2"
DPI = 100
# render::kMinFps, render::kMaxFps: the frame rates a run may have.
MIN_FPS, MAX_FPS = 1, 240
# A strike's contacts count until this long after its motion ends (docs/report.md).
STRIKE_TAIL_S = 0.3

# The contact sheet, in pixels: tiles of TILE_MIN_W..TILE_MAX_W wide (frames are
# scaled by an integer factor), SHEET_COLUMNS per strike.
SHEET_COLUMNS = 5
TILE_MIN_W, TILE_MAX_W = 160, 320
SHEET_MARGIN = 8
SHEET_TITLE_H = 30
SHEET_ROW_HEADER_H = 22
SHEET_TILE_LABEL_H = 28

PLOT_NAME = re.compile(r"^strike_[0-9]+\.png$")


class BadInput(Exception):
    """A missing or malformed input file: the message names it."""


def note(message):
    print("plot.py: " + message, file=sys.stderr)


# ---------------------------------------------------------------------------
# report.json


def _describe(value):
    return "null" if value is None else type(value).__name__


def _get(obj, key, where, kinds, path, nullable=False):
    """obj[key], checked to be one of `kinds` (bool is not a number)."""
    if not isinstance(obj, dict) or key not in obj:
        raise BadInput(f"{path}: {where}{key} is missing")
    value = obj[key]
    if value is None and nullable:
        return None
    ok = isinstance(value, kinds) and not (isinstance(value, bool) and bool not in kinds)
    if ok and isinstance(value, float) and not math.isfinite(value):
        ok = False
    if not ok:
        names = "number" if kinds == NUMBER else "/".join(k.__name__ for k in kinds)
        raise BadInput(f"{path}: {where}{key} must be a {names}, not {_describe(value)}")
    return value


NUMBER = (int, float)


def read_report(run_dir):
    path = os.path.join(run_dir, "report.json")
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except FileNotFoundError:
        raise BadInput(f"{path}: not found (is {run_dir} a naobox run folder?)") from None
    except (OSError, UnicodeDecodeError) as e:
        raise BadInput(f"{path}: cannot be read ({e})") from None
    try:
        report = json.loads(text)
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}:{e.lineno}:{e.colno}: not valid JSON ({e.msg})") from None
    if not isinstance(report, dict):
        raise BadInput(f"{path}: not a naobox report (a JSON object)")

    _get(report, "scenario", "", (str,), path)
    _get(report, "status", "", (str,), path)
    _get(report, "duration_s", "", NUMBER, path)
    _get(report, "simulated_s", "", NUMBER, path)
    _get(_get(report, "physics", "", (dict,), path), "step_s", "physics.", NUMBER, path)
    _get(_get(report, "servo", "", (dict,), path), "tick_s", "servo.", NUMBER, path)
    robots = _get(report, "robots", "", (dict,), path)
    for name in ROBOTS:
        robot = _get(robots, name, "robots.", (dict,), path)
        _get(robot, "start_torso_height_m", f"robots.{name}.", NUMBER, path)
        _get(robot, "fell_at_s", f"robots.{name}.", NUMBER, path, nullable=True)
    strikes = _get(report, "strikes", "", (list,), path)
    for i, s in enumerate(strikes):
        where = f"strikes[{i}]."
        if not isinstance(s, dict):
            raise BadInput(f"{path}: strikes[{i}] must be an object, not {_describe(s)}")
        robot = _get(s, "robot", where, (str,), path)
        if robot not in ROBOTS:
            raise BadInput(f"{path}: {where}robot must be red or blue, not {robot!r}")
        for key in ("kind", "limb", "target", "result", "plan_status"):
            _get(s, key, where, (str,), path)
        _get(s, "trajectory_ticks", where, (int,), path)
        for key in ("at_s", "fist_speed_m_s", "limb_momentum_kg_m_s", "body_momentum_kg_m_s",
                    "impact_impulse_kg_m_s", "impact_duration_s", "push_impulse_kg_m_s", "push_duration_s",
                    "struck_body_momentum_change_kg_m_s", "peak_force_n"):
            _get(s, key, where, NUMBER, path)
        if _get(s, "t_contact_s", where, NUMBER, path, nullable=True) is not None:
            _get(s, "struck_link", where, (str,), path)
    frames = _get(report, "frames", "", (dict,), path, nullable=True)
    if frames is not None:
        _get(frames, "count", "frames.", (int,), path)
        _get(frames, "dir", "frames.", (str,), path, nullable=True)
    return report


# ---------------------------------------------------------------------------
# timeseries.csv

COLUMNS = ["t_s", "contact_impulse_n_s"] + [
    f"{r}_{c}" for r in ROBOTS for c in ("torso_height_m", "lfist_speed_m_s", "rfist_speed_m_s")]


def timeseries_path(run_dir, report):
    """timeseries.csv, or a failed run's timeseries.csv.partial; None when the run wrote neither."""
    for name in ("timeseries.csv", "timeseries.csv.partial"):
        path = os.path.join(run_dir, name)
        if os.path.exists(path) and (name == "timeseries.csv" or report["status"] == "failed"):
            return path
    return None


def read_timeseries(path, np):
    """The columns plot.py uses, as {name: float array}."""
    try:
        with open(path, encoding="utf-8", newline="") as f:
            header = f.readline().rstrip("\r\n").split(",")
            missing = [c for c in COLUMNS if c not in header]
            if header == [""]:
                raise BadInput(f"{path}: empty (no header line)")
            if missing:
                raise BadInput(f"{path}:1: no column {', '.join(missing)} (not a naobox timeseries?)")
            index = [header.index(c) for c in COLUMNS]
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")  # "input contained no data": said below
                    data = np.loadtxt(f, delimiter=",", usecols=index, dtype=float, ndmin=2)
            except ValueError as e:
                raise BadInput(f"{path}: malformed ({e})") from None
    except OSError as e:
        raise BadInput(f"{path}: cannot be read ({e})") from None
    except UnicodeDecodeError as e:
        raise BadInput(f"{path}: not text ({e})") from None
    if data.shape[0] == 0:
        raise BadInput(f"{path}: holds no rows")
    if not np.all(np.isfinite(data)):
        row = int(np.argwhere(~np.isfinite(data))[0][0]) + 2
        raise BadInput(f"{path}:{row}: a value is not a finite number")
    series = {name: data[:, i] for i, name in enumerate(COLUMNS)}
    if np.any(np.diff(series["t_s"]) <= 0):
        raise BadInput(f"{path}: t_s does not increase row by row")
    return series


# ---------------------------------------------------------------------------
# Strikes


def opponent(robot):
    return "blue" if robot == "red" else "red"


def fist_column(strike):
    """The timeseries column of the striking fist's speed; None for a kick (no sole speed is written)."""
    return {"LArm": "lfist", "RArm": "rfist"}.get(strike["limb"])


def contact_window(strike):
    """(first contact, end of the impact, end of the push), s."""
    t0 = strike["t_contact_s"]
    t1 = t0 + strike["impact_duration_s"]
    return t0, t1, t1 + strike["push_duration_s"]


def motion_end(strike, report):
    """When the strike's contacts stop counting: its motion plus STRIKE_TAIL_S."""
    return strike["at_s"] + strike["trajectory_ticks"] * report["servo"]["tick_s"] + STRIKE_TAIL_S


def limb_momentum_bound(strike):
    """The most momentum the striking limb could carry along the attack (kg m/s).

    report.json's limb_momentum_bound_kg_m_s: the joint-speed limits times the
    limb's momentum per joint speed, at its configuration at first contact
    (docs/planner.md, "The momentum bound"). None in reports from before it,
    and for strikes without contact: then nothing is drawn.
    """
    return strike.get("limb_momentum_bound_kg_m_s")


def strike_title(i, strike):
    opp = opponent(strike["robot"])
    head = f"Strike {i}: {strike['robot']} {strike['kind']} ({strike['limb']} at {opp} {strike['target']})"
    if strike["t_contact_s"] is None:
        return head + f"\nno contact ({strike['result']}, plan {strike['plan_status']})"
    return (head + f"\n{strike['result']} on {opp}/{strike['struck_link']} at {strike['t_contact_s']:.3f} s: "
            f"impact impulse {strike['impact_impulse_kg_m_s']:.3f} N s")


def force_caption(report):
    step_ms = report["physics"]["step_s"] * 1e3
    return (f"Force: timeseries.csv's contact_impulse_n_s / step ({step_ms:g} ms), the sum of the impulse "
            "magnitudes of every red-blue contact in the step,\nnot only this strike's: a clinch or a guard "
            "resting on the other robot shows too. Phases as report.json's strike fields "
            "(docs/measurements.md).")


def step_stairs(ax, series, i0, i1, dt, **kw):
    t = series["t_s"]
    force = series["contact_impulse_n_s"][i0:i1] / dt
    edges = [t[i0] - dt] + list(t[i0:i1])
    ax.stairs(force, edges, **kw)
    return force


def plot_strike(plt, np, i, strike, report, series, path):
    dt = report["physics"]["step_s"]
    t = series["t_s"]
    robot = strike["robot"]
    contact = strike["t_contact_s"] is not None
    if contact:
        t0, t1, t2 = contact_window(strike)
        pad = max(0.03, 0.5 * (t2 - t0))
        lo, hi = t0 - pad, t2 + pad
    else:
        lo, hi = strike["at_s"], motion_end(strike, report)
    i0 = int(np.searchsorted(t, lo, side="left"))
    i1 = max(int(np.searchsorted(t, hi, side="right")), i0 + 1)
    i1 = min(i1, len(t))
    i0 = min(i0, i1 - 1)

    fig = plt.figure(figsize=(8.4, 7.2), dpi=DPI)
    grid = fig.add_gridspec(3, 1, height_ratios=[3, 2, 1.6], hspace=0.5, left=0.13, right=0.96, top=0.88,
                            bottom=0.13)
    ax_f = fig.add_subplot(grid[0])
    ax_v = fig.add_subplot(grid[1], sharex=ax_f)
    ax_m = fig.add_subplot(grid[2])
    fig.suptitle(strike_title(i, strike), fontsize=11)

    # Contact force, with the impact and the push shaded.
    force = step_stairs(ax_f, series, i0, i1, dt, color="#333333", linewidth=1.2,
                        label="contact force, all red-blue contacts")
    ax_f.set_ylabel("force (N)")
    ax_f.set_title("contact force between the robots", fontsize=9, loc="left")
    if contact:
        impact = f"impact {strike['impact_duration_s'] * 1e3:g} ms: {strike['impact_impulse_kg_m_s']:.3f} N s"
        ax_f.axvspan(t0, t1, color=IMPACT_COLOUR, alpha=0.35, linewidth=0, label=impact)
        if t2 > t1:
            ax_f.axvspan(t1, t2, color=PUSH_COLOUR, alpha=0.35, linewidth=0,
                         label=f"push {strike['push_duration_s'] * 1e3:g} ms: {strike['push_impulse_kg_m_s']:.3f} N s")
        ax_f.axvline(t0, color=COLOURS[robot], linewidth=0.8, linestyle=":")
    else:
        ax_f.text(0.5, 0.5, f"no contact: {strike['result']}", transform=ax_f.transAxes, ha="center",
                  va="center", fontsize=12, color="#777777")
    if len(force) and force.max() <= 0:
        ax_f.set_ylim(0, 1)
    ax_f.legend(fontsize=7, loc="upper right")
    ax_f.grid(alpha=0.3)

    # The striking fist's speed.
    column = fist_column(strike)
    if column is not None:
        ax_v.plot(t[i0:i1], series[f"{robot}_{column}_speed_m_s"][i0:i1], color=COLOURS[robot],
                  linewidth=1.2, label=f"{robot}'s {'left' if column == 'lfist' else 'right'} fist")
    else:
        ax_v.text(0.5, 0.5, "timeseries.csv has no sole speed", transform=ax_v.transAxes, ha="center",
                  va="center", fontsize=9, color="#777777")
    if contact:
        ax_v.plot([t0], [strike["fist_speed_m_s"]], "o", color="black", markersize=4,
                  label=f"report: {strike['fist_speed_m_s']:.2f} m/s at first contact")
        ax_v.axvspan(t0, t1, color=IMPACT_COLOUR, alpha=0.25, linewidth=0)
        if t2 > t1:
            ax_v.axvspan(t1, t2, color=PUSH_COLOUR, alpha=0.25, linewidth=0)
    ax_v.set_ylabel("speed (m/s)")
    ax_v.set_xlabel("t (s)")
    ax_v.set_title("striking fist" if column else "striking sole", fontsize=9, loc="left")
    ax_v.set_xlim(t[i0] - dt, t[i1 - 1])
    ax_v.set_ylim(bottom=0)
    if ax_v.get_legend_handles_labels()[0]:
        ax_v.legend(fontsize=7, loc="upper right")
    ax_v.grid(alpha=0.3)

    # Momentum and impulses at first contact: what the report gives.
    ax_m.set_title("at first contact (report.json)", fontsize=9, loc="left")
    if contact:
        rows = [("limb momentum", strike["limb_momentum_kg_m_s"], COLOURS[robot]),
                ("attacker's body", strike["body_momentum_kg_m_s"], "#999999"),
                ("impact impulse", strike["impact_impulse_kg_m_s"], IMPACT_COLOUR),
                ("push impulse", strike["push_impulse_kg_m_s"], PUSH_COLOUR),
                ("struck body \u0394p", strike["struck_body_momentum_change_kg_m_s"], "#7d3c98")]
        y = np.arange(len(rows))[::-1]
        ax_m.barh(y, [r[1] for r in rows], color=[r[2] for r in rows], height=0.7)
        ax_m.set_yticks(y, [r[0] for r in rows], fontsize=7)
        top = max(r[1] for r in rows) or 1.0
        for yy, (_, value, _) in zip(y, rows):
            ax_m.text(value + 0.01 * top, yy, f"{value:.3f}", va="center", fontsize=7)
        bound = limb_momentum_bound(strike)
        if bound is not None:
            ax_m.axvline(bound, color=COLOURS[robot], linestyle="--", linewidth=1,
                         label=f"limb momentum bound {bound:.3f} (joint-speed limits, base still)")
            ax_m.legend(fontsize=7, loc="lower right")
            top = max(top, bound)
        ax_m.set_xlim(0, top * 1.18)
        ax_m.set_xlabel("kg m/s = N s")
        ax_m.grid(alpha=0.3, axis="x")
    else:
        ax_m.set_axis_off()
        ax_m.text(0.0, 0.5, "no contact: no momentum or impulse measured", transform=ax_m.transAxes,
                  fontsize=9, color="#777777")

    fig.text(0.01, 0.01, force_caption(report), fontsize=7, color="#555555", va="bottom")
    save(fig, path, plt)


# ---------------------------------------------------------------------------
# The fight


def strike_label(i, strike):
    if strike["t_contact_s"] is None:
        return f"{i}: {strike['result']}"
    return f"{i}: {strike['impact_impulse_kg_m_s']:.3f} N s"


def plot_fight(plt, np, report, series, path):
    t = series["t_s"]
    dt = report["physics"]["step_s"]
    fig = plt.figure(figsize=(10, 6.2), dpi=DPI)
    grid = fig.add_gridspec(2, 1, height_ratios=[3, 1.4], hspace=0.12, left=0.08, right=0.98, top=0.9,
                            bottom=0.1)
    ax_h = fig.add_subplot(grid[0])
    ax_c = fig.add_subplot(grid[1], sharex=ax_h)
    title = f"{report['scenario']}: the fight"
    if report["status"] != "ok":
        title += f" (failed at t = {report['simulated_s']:.3f} s)"
    fig.suptitle(title, fontsize=12)

    for name in ROBOTS:
        robot = report["robots"][name]
        ax_h.plot(t, series[f"{name}_torso_height_m"], color=COLOURS[name], linewidth=1.3,
                  label=f"{name} torso height")
        ax_h.axhline(0.6 * robot["start_torso_height_m"], color=COLOURS[name], linewidth=0.7, linestyle=":")
        if robot["fell_at_s"] is not None:
            ax_h.axvline(robot["fell_at_s"], color=COLOURS[name], linewidth=1.5, linestyle="--",
                         label=f"{name} fell at {robot['fell_at_s']:.2f} s")
    ax_h.plot([], [], color="#777777", linewidth=0.7, linestyle=":", label="fall threshold (60% of start)")

    heights = np.concatenate([series[f"{n}_torso_height_m"] for n in ROBOTS])
    top = max(float(heights.max()), max(report["robots"][n]["start_torso_height_m"] for n in ROBOTS)) * 1.12
    ax_h.set_ylim(0, top)
    ax_h.set_ylabel("torso height (m)")
    ax_h.grid(alpha=0.3)

    ax_c.plot(t - 0.5 * dt, series["contact_impulse_n_s"] / dt, color="#333333", linewidth=0.8)
    ax_c.set_ylabel("contact force (N)")
    ax_c.set_xlabel("t (s)")
    ax_c.grid(alpha=0.3)
    ax_c.set_xlim(0, max(float(t[-1]), report["duration_s"]))
    ax_c.set_ylim(bottom=0)

    for i, strike in enumerate(report["strikes"], start=1):
        colour = COLOURS[strike["robot"]]
        y = top * (0.95 if i % 2 else 0.88)
        if strike["t_contact_s"] is None:
            end = min(motion_end(strike, report), float(t[-1]))
            for ax in (ax_h, ax_c):
                ax.axvspan(strike["at_s"], end, color=colour, alpha=0.06, hatch="//", linewidth=0)
            ax_h.text(strike["at_s"], y, " " + strike_label(i, strike), color=colour, fontsize=8, va="top")
            continue
        t0 = strike["t_contact_s"]
        for ax in (ax_h, ax_c):
            ax.axvspan(strike["at_s"], t0, color=colour, alpha=0.07, linewidth=0)
            ax.axvline(t0, color=colour, linewidth=1.1)
        ax_h.text(t0, y, " " + strike_label(i, strike), color=colour, fontsize=8, va="top")
    handles, labels = ax_h.get_legend_handles_labels()
    ax_h.legend(handles, labels, fontsize=8, loc="lower left")
    fig.text(0.01, 0.01,
             "Strikes: shaded from the action's start to its first contact (a line, labelled with the impact "
             "impulse); hatched: no contact. Contact force: all red-blue contacts.",
             fontsize=7, color="#555555")
    save(fig, path, plt)


# ---------------------------------------------------------------------------
# The contact sheet


def infer_fps(report):
    """The frame rate, from the frame count (report.json does not hold it): the
    rates in [MIN_FPS, MAX_FPS] that give frames.count frames. A run writes
    frame k when the physics reaches k / fps (within half a step), up to
    floor(duration_s * fps) frames. Returns (fps, ambiguous)."""
    count = report["frames"]["count"]
    duration, simulated = report["duration_s"], report["simulated_s"]
    half = 0.5 * report["physics"]["step_s"]

    def frames_at(fps):
        return min(math.floor(duration * fps + 1e-9), math.floor((simulated + half) * fps + 1e-9))

    fits = [f for f in range(MIN_FPS, MAX_FPS + 1) if frames_at(f) == count]
    if not fits:
        return None, False
    if 30 in fits:  # the default
        return 30, len(fits) > 1
    return fits[0], len(fits) > 1


def tile_factor(width):
    """(upscale, downscale) integer factors bringing a frame's width into the tile range."""
    if width < TILE_MIN_W:
        return -(-TILE_MIN_W // width), 1
    if width > TILE_MAX_W:
        return 1, -(-width // TILE_MAX_W)
    return 1, 1


def tile_size(frame_w, frame_h):
    up, down = tile_factor(frame_w)
    return frame_w * up // down, frame_h * up // down


def sheet_size(tile_w, tile_h, rows):
    """The contact sheet's (width, height) in pixels for `rows` strikes."""
    width = SHEET_MARGIN + SHEET_COLUMNS * (tile_w + SHEET_MARGIN)
    row_h = SHEET_ROW_HEADER_H + tile_h + SHEET_TILE_LABEL_H + SHEET_MARGIN
    return width, SHEET_TITLE_H + rows * row_h


def sheet_frames(strike, report, fps, count):
    """The SHEET_COLUMNS frames of a strike's row: (frame number, label, the time the label counts
    from). A number outside [1, count] is a frame the run does not have (a blank tile)."""
    step = max(1, round(0.1 * fps))
    if strike["t_contact_s"] is not None:
        t0, _, t2 = contact_window(strike)
        before = math.floor(t0 * fps + 1e-9)  # the last frame before the first contact step
        after = max(math.ceil(t2 * fps - 1e-9), before + 1)  # the first after the push
        return [(before - 2 * step, "before", t0), (before - step, "before", t0),
                (before, "last before contact", t0), (after, "after the push", t0), (after + step, "after", t0)]
    # No contact: from the strike's start to the end of its motion (or of the run).
    start = strike["at_s"]
    end = min(motion_end(strike, report), count / fps)
    picks = []
    for j in range(SHEET_COLUMNS):
        k = round((start + max(0.0, end - start) * j / (SHEET_COLUMNS - 1)) * fps)
        picks.append((k, "start" if j == 0 else "no contact", start))
    return picks


def load_frame(plt, np, path, up, down, tile_w, tile_h):
    image = plt.imread(path)
    if image.dtype != np.float32 and image.dtype != np.float64:
        image = image.astype(np.float32) / 255.0
    if image.ndim == 2:
        image = np.stack([image] * 3, axis=-1)
    image = image[:, :, :3]
    if down > 1:
        h, w = image.shape[0] // down * down, image.shape[1] // down * down
        image = image[:h, :w].reshape(h // down, down, w // down, down, 3).mean(axis=(1, 3))
    if up > 1:
        image = image.repeat(up, axis=0).repeat(up, axis=1)
    tile = np.full((tile_h, tile_w, 3), 0.85, dtype=np.float32)
    h, w = min(tile_h, image.shape[0]), min(tile_w, image.shape[1])
    tile[:h, :w] = image[:h, :w]
    return tile


def plot_contact_sheet(plt, np, report, frames_dir, fps, path):
    """Writes the sheet; returns None, or why there is none."""
    count = report["frames"]["count"]
    strikes = report["strikes"]
    first = os.path.join(frames_dir, "frame_000001.png")
    try:
        probe = plt.imread(first)
    except (OSError, ValueError, SyntaxError) as e:
        return f"{first}: cannot be read as a PNG ({e})"
    frame_h, frame_w = probe.shape[0], probe.shape[1]
    up, down = tile_factor(frame_w)
    tile_w, tile_h = tile_size(frame_w, frame_h)
    width, height = sheet_size(tile_w, tile_h, len(strikes))

    canvas = np.ones((height, width, 3), dtype=np.float32)
    labels = []  # (x, y, text, size, colour, weight, alignment), pixels from the top left
    labels.append((SHEET_MARGIN, SHEET_TITLE_H / 2,
                   f"{report['scenario']}: frames around each strike ({fps} fps, frame k shows t = k/fps)",
                   10, "black", "bold", "left"))
    row_h = SHEET_ROW_HEADER_H + tile_h + SHEET_TILE_LABEL_H + SHEET_MARGIN
    for r, strike in enumerate(strikes):
        y0 = SHEET_TITLE_H + r * row_h
        opp = opponent(strike["robot"])
        if strike["t_contact_s"] is None:
            header = (f"{r + 1}. {strike['robot']} {strike['kind']} {strike['limb']} at {opp} {strike['target']}: "
                      f"no contact ({strike['result']}); from its start at {strike['at_s']:.2f} s")
        else:
            header = (f"{r + 1}. {strike['robot']} {strike['kind']} {strike['limb']} -> {opp}/{strike['struck_link']} "
                      f"({strike['result']}): impact {strike['impact_impulse_kg_m_s']:.3f} N s at "
                      f"{strike['t_contact_s']:.3f} s")
        labels.append((SHEET_MARGIN, y0 + SHEET_ROW_HEADER_H / 2, header, 8, COLOURS[strike["robot"]], "bold", "left"))
        for c, (k, role, t_ref) in enumerate(sheet_frames(strike, report, fps, count)):
            x = SHEET_MARGIN + c * (tile_w + SHEET_MARGIN)
            y = y0 + SHEET_ROW_HEADER_H
            frame = os.path.join(frames_dir, f"frame_{k:06d}.png")
            missing = None
            if k < 1:
                missing = "before the first frame"
            elif k > count:
                missing = "after the last frame"
            else:
                try:
                    canvas[y:y + tile_h, x:x + tile_w] = load_frame(plt, np, frame, up, down, tile_w, tile_h)
                except (OSError, ValueError, SyntaxError):
                    missing = f"no frame_{k:06d}.png"
            if missing:
                canvas[y:y + tile_h, x:x + tile_w] = 0.88
                labels.append((x + tile_w / 2, y + tile_h / 2, missing, 7, "#555555", "normal", "center"))
            t = k / fps
            text = f"t {t:.3f} s ({(t - t_ref) * 1e3:+.0f} ms)\n{role}" if 1 <= k <= count else role
            labels.append((x, y + tile_h + SHEET_TILE_LABEL_H / 2, text, 7, "#333333", "normal", "left"))

    fig = plt.figure(figsize=(width / DPI, height / DPI), dpi=DPI)
    fig.figimage(canvas, xo=0, yo=0, origin="upper")  # pixel for pixel: no resampling
    for x, y, text, size, colour, weight, ha in labels:
        fig.text(x / width, 1 - y / height, text, fontsize=size, color=colour, fontweight=weight, va="center",
                 ha=ha)
    save(fig, path, plt)
    return None


# ---------------------------------------------------------------------------


def save(fig, path, plt):
    buf = io.BytesIO()
    # No Software/date metadata: the same run gives the same bytes.
    fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    plt.close(fig)
    try:
        with open(path, "wb") as f:
            f.write(buf.getvalue())
    except OSError as e:
        raise WriteFailed(f"{path}: cannot be written ({e.strerror or e})") from None
    print(f"wrote {path}", flush=True)


class WriteFailed(Exception):
    pass


def import_plotting():
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        matplotlib.rcdefaults()  # not the user's matplotlibrc: the same run gives the same plots
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        note(f"needs numpy and matplotlib ({e}): apt-get install python3-matplotlib")
        sys.exit(EXIT_NO_MATPLOTLIB)
    matplotlib.rcParams["svg.hashsalt"] = "naobox"
    matplotlib.rcParams["path.simplify"] = True
    return np, plt


def remove_stale(path):
    """Removes an earlier run's output file that this run does not replace."""
    try:
        if os.path.isfile(path) and not os.path.islink(path):
            os.remove(path)
    except OSError as e:
        raise WriteFailed(f"{path}: cannot be removed ({e.strerror or e})") from None


def make_plots(run_dir, into, fps_override=None):
    report = read_report(run_dir)
    ts_path = timeseries_path(run_dir, report)
    frames = report["frames"]
    frames_dir, no_sheet = None, None
    if frames is None or not frames.get("dir") or frames["count"] <= 0:
        no_sheet = "the run has no frames"
    else:
        frames_dir = os.path.join(run_dir, frames["dir"])
        if not os.path.isdir(frames_dir):
            no_sheet = f"{frames_dir}: not found (report.json says the run wrote {frames['count']} frames there)"
    if no_sheet is None and not report["strikes"]:
        no_sheet = "the run has no strikes"
    fps = fps_override
    if no_sheet is None and fps is None:
        fps, ambiguous = infer_fps(report)
        if fps is None:
            raise BadInput(f"{os.path.join(run_dir, 'report.json')}: frames.count {frames['count']} fits no frame "
                           f"rate in [{MIN_FPS}, {MAX_FPS}] for the run's duration: give --fps")
        if ambiguous:
            note(f"frames.count fits more than one frame rate: taken as {fps} fps (--fps sets it)")
    np, plt = import_plotting()
    series = read_timeseries(ts_path, np) if ts_path else None

    plots_dir = os.path.join(into, "plots")
    try:
        os.makedirs(plots_dir, exist_ok=True)
        names = os.listdir(plots_dir)
    except OSError as e:
        raise WriteFailed(f"{plots_dir}: cannot be written ({e.strerror or e})") from None
    strikes = len(report["strikes"]) if series is not None else 0
    keep = {f"strike_{i:02d}.png" for i in range(1, strikes + 1)}
    for name in sorted(names):
        if PLOT_NAME.match(name) and name not in keep:
            remove_stale(os.path.join(plots_dir, name))

    if series is None:
        note(f"{os.path.join(run_dir, 'timeseries.csv')}: the run wrote no timeseries: no strike or fight plots")
        remove_stale(os.path.join(plots_dir, "fight.png"))
        try:
            os.rmdir(plots_dir)  # nothing in it: no plots/ folder that looks like the plots
        except OSError:
            pass
    else:
        for i, strike in enumerate(report["strikes"], start=1):
            plot_strike(plt, np, i, strike, report, series, os.path.join(plots_dir, f"strike_{i:02d}.png"))
        plot_fight(plt, np, report, series, os.path.join(plots_dir, "fight.png"))

    sheet = os.path.join(into, "contact_sheet.png")
    if no_sheet is None:
        no_sheet = plot_contact_sheet(plt, np, report, frames_dir, fps, sheet)
    if no_sheet is not None:
        note(no_sheet + ": no contact sheet")
        remove_stale(sheet)


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="plot.py", description="Plots and a contact sheet for a naobox run (docs/plots.md).")
    parser.add_argument("run_dir", metavar="RUN_DIR",
                        help="a naobox output folder (report.json, timeseries.csv, frames/)")
    parser.add_argument("--into", metavar="DIR", help="write DIR/plots/ and DIR/contact_sheet.png (default: RUN_DIR)")
    parser.add_argument("--fps", type=int, help="the run's frame rate (default: from report.json's frame count)")
    args = parser.parse_args(argv)
    if args.fps is not None and not MIN_FPS <= args.fps <= MAX_FPS:
        parser.error(f"--fps must be in [{MIN_FPS}, {MAX_FPS}]")
    try:
        make_plots(args.run_dir, args.into or args.run_dir, args.fps)
    except BadInput as e:
        note(f"error: {e}")
        return EXIT_BAD_INPUT
    except WriteFailed as e:
        note(f"error: {e}")
        return EXIT_WRITE_FAILED
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
