"""Parameter sweeps: one fight per point of a grid, on Dask (docs/python.md).

    import naobox
    df = naobox.sweep("scenarios/step_strike.yaml",
                      {"actions[0].step_strike.step_m": [0.0, 0.02, 0.04, 0.06]})
    df[["actions[0].step_strike.step_m", "strike0_impact_impulse_n_s"]]

Each point's scenario is the base scenario's YAML, loaded with PyYAML, with
the point's fields set, dumped again; it is validated here (a bad value
raises naobox.InputError before anything runs) and run on a dask.distributed
cluster: the Client given, one at a scheduler address, or a LocalCluster of
two single-threaded worker processes made (and closed) for the sweep.

From the shell:

    python3 -m naobox.sweep scenarios/step_strike.yaml \\
        --set actions[0].step_strike.step_m=0.0,0.02,0.04 --csv out.csv
"""

import argparse
import hashlib
import itertools
import json
import os
import re
import sys
import types

import yaml

import naobox

__all__ = ["sweep", "grid_points", "point_yaml", "set_field", "parse_path", "summarize", "main"]

_PATH = re.compile(r"[^.\[\]]+(?:\[\d+\]|\.[^.\[\]]+)*")
_TOKEN = re.compile(r"\[(\d+)\]|([^.\[\]]+)")


def parse_path(path):
    """A field path as its parts: "actions[1].step_strike.step_m" -> ["actions", 1, "step_strike", "step_m"]."""
    if not isinstance(path, str) or not _PATH.fullmatch(path):
        raise ValueError("field path %r: expected dotted keys with [i] list indices, "
                         "like 'robots.distance_m' or 'actions[0].step_strike.step_m'" % (path,))
    return [int(i) if i else key for i, key in _TOKEN.findall(path)]


def set_field(doc, path, value):
    """Sets the field at `path` in a loaded YAML document (dicts and lists), in place.

    Missing mapping keys on the way are created (so "physics.step_s" works on a
    scenario without a physics section); list indices must exist.
    """
    parts = parse_path(path)
    node = doc
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        where = _format_path(parts[:i]) or "the scenario"
        if isinstance(part, int):
            if not isinstance(node, list):
                raise ValueError("field path %r: %s is not a list" % (path, where))
            if part >= len(node):
                raise ValueError("field path %r: %s has %d entries, no [%d]" % (path, where, len(node), part))
        else:
            if not isinstance(node, dict):
                raise ValueError("field path %r: %s is not a mapping" % (path, where))
            if not last and part not in node:
                node[part] = {}
        if last:
            node[part] = value
        else:
            node = node[part]
    return doc


def _format_path(parts):
    out = ""
    for p in parts:
        out += "[%d]" % p if isinstance(p, int) else ("." if out else "") + p
    return out


def point_yaml(base_yaml, assignments):
    """The YAML of one point: `base_yaml` with each field path in `assignments` set."""
    doc = yaml.safe_load(base_yaml)
    if not isinstance(doc, dict):
        raise ValueError("the base scenario is not a YAML mapping")
    for path, value in assignments.items():
        set_field(doc, path, value)
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


def grid_points(grid):
    """The cartesian product of a grid {field path: [values]} as a list of dicts
    (the last field varies fastest)."""
    if not grid:
        return [{}]
    keys = list(grid)
    values = []
    for k in keys:
        v = grid[k]
        if isinstance(v, (str, bytes)) or not hasattr(v, "__iter__"):
            v = [v]
        v = list(v)
        if not v:
            raise ValueError("grid: %r has no values" % k)
        values.append(v)
    return [dict(zip(keys, combo)) for combo in itertools.product(*values)]


def _base(scenario):
    """(YAML text, file name anchoring relative paths) of the base scenario."""
    if isinstance(scenario, naobox.Scenario):
        raise TypeError("sweep: give the scenario's path or YAML text, not a naobox.Scenario "
                        "(each point is made from the YAML; set duration_s and the rest in the grid)")
    if isinstance(scenario, os.PathLike) or (
            isinstance(scenario, str) and "\n" not in scenario and
            (os.path.isfile(scenario) or scenario.endswith((".yaml", ".yml")))):
        path = os.fspath(scenario)
        try:
            with open(path, encoding="utf-8") as f:
                return f.read(), os.path.abspath(path)
        except OSError as e:
            raise naobox.InputError("%s: error: %s" % (path, e.strerror)) from None
    if isinstance(scenario, str):
        return scenario, os.path.join(os.getcwd(), "<sweep>")
    raise TypeError("sweep: expected a scenario path or YAML text, got " + type(scenario).__name__)


def _run_point(text, file):
    # On a worker: one fight, its report.json text.
    return naobox.run_json(naobox.parse(text, file))


def _plain(value):
    # numpy scalars from a grid given as arrays -> Python numbers for PyYAML.
    item = getattr(value, "item", None)
    return item() if callable(item) and not isinstance(value, (list, dict, str)) else value


def summarize(report_json):
    """The chosen figures of one report (its text or dict) as flat columns: status,
    who fell, and for each strike i: kind, impact impulse (N s), fist speed,
    contact, hit, blocked, struck link, push impulse; plus the report's SHA-256."""
    text = report_json if isinstance(report_json, str) else json.dumps(report_json, indent=2)
    r = json.loads(text) if isinstance(report_json, str) else report_json
    row = {"status": r["status"], "error": r["error"], "simulated_s": r["simulated_s"]}
    for name in ("red", "blue"):
        row[name + "_fell"] = bool(r["robots"][name]["fell"])
    row["anyone_fell"] = row["red_fell"] or row["blue_fell"]
    for i, s in enumerate(r["strikes"]):
        p = "strike%d_" % i
        row[p + "kind"] = s["kind"]
        row[p + "robot"] = s["robot"]
        row[p + "impact_impulse_n_s"] = s["impact_impulse_kg_m_s"]
        row[p + "fist_speed_m_s"] = s["fist_speed_m_s"]
        row[p + "contact"] = s["struck_link"] is not None
        row[p + "hit"] = s["hit"]
        row[p + "blocked"] = s["blocked"]
        row[p + "struck_link"] = s["struck_link"]
        row[p + "push_impulse_n_s"] = s["push_impulse_kg_m_s"]
    row["hits"] = len(r["hits"])
    # The report carries no hash of its own: this one is of its text.
    row["report_sha256"] = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return row


def sweep(scenario, grid, client=None, scheduler=None, csv=None, n_workers=2):
    """Runs one fight per point of `grid` on Dask; returns a pandas.DataFrame.

    scenario   a scenario file's path, or scenario YAML text
    grid       {field path: [values]}: "robots.distance_m", "actions[0].step_strike.step_m",
               "physics.step_s", ... (dotted keys, [i] list indices); the cartesian
               product of the lists is run, one row per point
    client     a dask.distributed.Client to run on; or
    scheduler  a scheduler address ("tcp://host:8786"): a Client is opened and closed;
               neither: a LocalCluster(n_workers, threads_per_worker=1, processes=True)
               is made for the sweep and closed after it
    csv        also write the table to this CSV file

    The rows: the grid's values (a column per field path), then summarize()'s
    figures, then report_json, the full report.json text of that point's run.
    Every point is validated before any runs: a bad value raises
    naobox.InputError. The workers must be able to import naobox.
    """
    import pandas as pd

    base_text, file = _base(scenario)
    points = [{k: _plain(v) for k, v in p.items()} for p in grid_points(grid)]
    # Bad input raises here, before a cluster is started: the base scenario's
    # errors located in its file, a point's at the field it sets.
    naobox.parse(base_text, file)
    texts = []
    for i, point in enumerate(points):
        text = point_yaml(base_text, point)
        try:
            naobox.parse(text, file)
        except naobox.InputError as e:
            raise _point_error(e, i, point) from None
        texts.append(text)

    reports = _compute(texts, file, client, scheduler, n_workers)

    rows = []
    for point, report in zip(points, reports):
        row = dict(point)
        row.update(summarize(report))
        row["report_json"] = report
        rows.append(row)
    df = pd.DataFrame(rows)
    if csv is not None:
        df.to_csv(csv, index=False)
    return df


def _point_error(e, i, point):
    # The line and column of the generated YAML mean nothing to the caller:
    # the error names the file, the field and the point instead.
    where = ", ".join("%s=%s" % (k, yaml.safe_dump(v, default_flow_style=True).strip().removesuffix("\n...")
                                 .strip()) for k, v in point.items())
    parts = [p for p in (e.file, "error: " + (e.field + ": " if e.field else "") + e.reason) if p]
    error = naobox.InputError("%s (sweep point %d: %s)" % (": ".join(parts), i, where))
    error.file, error.line, error.column, error.field = e.file, 0, 0, e.field
    error.reason = "%s (sweep point %d: %s)" % (e.reason, i, where)
    return error


def _compute(texts, file, client, scheduler, n_workers):
    if not texts:
        return []
    from dask.distributed import Client, LocalCluster

    if client is not None:
        return _gather(client, texts, file)
    if scheduler is not None:
        with Client(scheduler) as c:
            return _gather(c, texts, file)
    import multiprocessing
    if getattr(multiprocessing.current_process(), "_inheriting", False):
        # A worker process (started by spawn) importing a script that sweeps
        # at its top level: it would start a cluster of its own, and so on.
        raise RuntimeError("naobox.sweep: called while a worker process imports the main script; "
                           "put the script's sweep under `if __name__ == \"__main__\":` (docs/python.md)")
    with LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as c:
        return _gather(c, texts, file)


def _gather(client, texts, file):
    futures = client.map(_run_point, texts, [file] * len(texts), pure=False)
    return client.gather(futures)


def _parse_set(spec):
    path, sep, values = spec.partition("=")
    if not sep or not path or not values:
        raise argparse.ArgumentTypeError("--set %r: expected FIELD=V1,V2,... (e.g. robots.distance_m=0.30,0.32)" % spec)
    parse_path(path)
    return path, [yaml.safe_load(v) for v in values.split(",")]


def main(argv=None):
    """python3 -m naobox.sweep SCENARIO --set FIELD=V1,V2 ... [--csv out.csv] [--scheduler ADDR]"""
    parser = argparse.ArgumentParser(
        prog="python3 -m naobox.sweep",
        description="Run one fight per point of a parameter grid on Dask and print a table of "
                    "the figures (docs/python.md).",
        epilog="example: python3 -m naobox.sweep scenarios/step_strike.yaml "
               "--set actions[0].step_strike.step_m=0.0,0.02,0.04 --set robots.distance_m=0.29,0.30 "
               "--csv sweep.csv")
    parser.add_argument("scenario", help="the base scenario file (docs/scenarios.md)")
    parser.add_argument("--set", dest="sets", metavar="FIELD=V1,V2,...", type=_parse_set, action="append",
                        default=[], help="a field path (dotted keys, [i] list indices) and its values, "
                                         "each read as YAML; repeat for a grid (the cartesian product)")
    parser.add_argument("--csv", metavar="FILE", help="also write the table (with each report's JSON) here")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="a dask scheduler (tcp://host:8786); default: a local cluster")
    parser.add_argument("--workers", type=int, default=2, metavar="N",
                        help="worker processes of the local cluster (default 2)")
    args = parser.parse_args(argv)

    from naobox.sweep import sweep as run_sweep  # the importable module: what the workers unpickle

    try:
        df = run_sweep(args.scenario, dict(args.sets), scheduler=args.scheduler, csv=args.csv,
                       n_workers=args.workers)
    except naobox.InputError as e:
        print("naobox.sweep: " + str(e), file=sys.stderr)
        return 2
    import pandas as pd
    with pd.option_context("display.max_columns", None, "display.width", 200):
        print(df.drop(columns=["report_json"]).to_string(index=False))
    return 0


class _CallableModule(types.ModuleType):
    """naobox.sweep is this module; calling it calls sweep()."""

    def __call__(self, *args, **kwargs):
        return sweep(*args, **kwargs)


if __name__ == "__main__":
    sys.exit(main())
else:
    sys.modules[__name__].__class__ = _CallableModule
