"""The scoreboard of a suite: per-family statistics, normalised scores, probability of improvement, profiles.

Every definition is in :mod:`auvbench.studies.aggregate` (IQM, stratified bootstrap, wins, profiles, scores, ECDFs)
and :mod:`auvbench.studies.stats` (Wilson interval, CVaR95). What this module fixes:

- the **path error** of a run is the RMS distance to the path in the cross-section, sqrt(y_e_rmse^2 +
  z_e_rmse^2) (the RMSE of sqrt(y_e^2 + z_e^2) over the same samples), infinite if the run failed; the
  normalised scores, the probability of improvement and the performance profiles are of this error;
- per family and method: mean, median and IQM of y_e, z_e (RMSE and MAE) and of the path error over the
  finished runs, each with a 95 % bootstrap interval (2,000 resamples seeded by the family's seed); CVaR95;
  the failure rate with its Wilson interval; the share of runs reaching each fixed target (entering it for
  good at least DWELL_S before the end: a later entry is censored) and the median time to it (inf when fewer
  than half reach it); median peak inputs; mean saturation shares (vehicle
  actuators only);
- across families, only on the families every method ran (a python law cannot run sampled control): the
  mean, IQM and median of the normalised scores with stratified-bootstrap intervals (a failed run scores the
  floor, so the mean counts failures and the IQM does not see up to a quarter of them), the pooled failure
  rate, the same split between the ideal-plant and the real-vehicle families (``aggregate_by_plant``), the
  probability of improvement of each method over each other (every family weighs the same), and the
  performance profiles over every paired draw.

The scoreboard holds no time or machine facts, so it is bit-identical whatever the executor or --jobs.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from auvbench._version import __version__
from auvbench.core.errors import ResultsError
from auvbench.core.jsonfile import read_json
from auvbench.core.metrics import TARGET_KEYS, TARGETS
from auvbench.studies import aggregate as agg
from auvbench.studies.stats import cvar, wilson

SCHEMA_ID = "auvbench-scoreboard/1"
SCORED = ("failure_rate", "score_iqm", "score_mean")  # the statistics every row has, each with its interval
AGGREGATES = ("mean", "iqm", "median")  # of the normalised scores across families
#: Family groups on a vehicle with propeller and fins (the rest run the ideal plant): the standing is split so.
REAL_VEHICLE_GROUPS = ("realism", "remus")
ENDS = ("", "_low", "_high")
REPS = 2000  # bootstrap resamples
ERROR_METRICS = ("y_e_rmse", "z_e_rmse", "y_e_mae", "z_e_mae", "path_rmse")
PEAKS = ("peak_X", "peak_M", "peak_N")
SATURATION = ("sat_prop", "sat_stern", "sat_rudder")
ECDF_POINTS = 61  # time grid of the stored fixed-target ECDFs, 0 to the scenario's duration
#: A target counts as reached when the run enters it for good at least DWELL_S before its end, or DWELL_SHARE
#: of the run if that is shorter (a short tutorial run).
DWELL_S, DWELL_SHARE = 20.0, 0.1


def path_errors(df) -> np.ndarray:
    """sqrt(y_e_rmse^2 + z_e_rmse^2) per row of a runs table; inf where the run failed."""
    failed = df["diverged"].astype(bool).to_numpy()
    y, z = df["y_e_rmse"].to_numpy(dtype=float), df["z_e_rmse"].to_numpy(dtype=float)
    return np.where(failed, np.inf, np.hypot(y, z))


def _paired_matrix(df, methods: list[str], column) -> np.ndarray:
    """(runs, methods) of one column (or of a function of the table), rows in run order."""
    values = column(df) if callable(column) else df[column].to_numpy(dtype=float)
    frame = df[["run", "method"]].assign(v=values)
    return frame.pivot(index="run", columns="method", values="v")[methods].to_numpy(dtype=float)


def _ci(values, fn, seed: int) -> tuple[float, float, float]:
    return agg.stratified_bootstrap_ci([values], fn, reps=REPS, seed=seed) if len(values) else (math.nan,) * 3


def _method_row(fam, name: str, g, w: float, seed: int) -> dict[str, Any]:
    failed = g["diverged"].astype(bool).to_numpy()
    n, k = int(failed.size), int(failed.sum())
    lo, hi = wilson(k, n)
    row: dict[str, Any] = {"family": fam.name, "group": fam.group, "method": name, "n": n, "failures": k}
    row.update(failure_rate=k / n if n else math.nan, failure_rate_low=lo, failure_rate_high=hi)
    errors = {m: g[m].to_numpy(dtype=float)[~failed] for m in ERROR_METRICS[:-1]}
    errors["path_rmse"] = path_errors(g)[~failed]
    for metric, v in errors.items():
        for stat, fn in agg.LOCATIONS.items():
            row[f"{metric}_{stat}"], row[f"{metric}_{stat}_low"], row[f"{metric}_{stat}_high"] = _ci(v, fn, seed)
        row[f"{metric}_cvar95"] = float(cvar(v)) if v.size else math.nan
    scores = agg.normalised_scores(path_errors(g), w) if w > 0 else np.zeros(0)
    for stat in ("iqm", "mean"):
        row[f"score_{stat}"], row[f"score_{stat}_low"], row[f"score_{stat}_high"] = _ci(
            scores, agg.LOCATIONS[stat], seed
        )
    times = reached_times(g, fam.study.scenario.duration)
    for j, eps in enumerate(TARGETS):
        t = times[:, j]
        row[f"reached_{eps:g}"] = float(np.mean(np.isfinite(t)))
        row[f"median_t_{eps:g}"] = float(np.median(t))  # inf when fewer than half reach it
    for peak in PEAKS:
        v = g[peak].to_numpy(dtype=float)[~failed]
        row[f"{peak}_median"] = float(np.median(v)) if v.size else math.nan
    for sat in SATURATION:
        v = g[sat].to_numpy(dtype=float)[~failed] if sat in g else np.zeros(0)
        row[f"{sat}_mean"] = float(np.mean(v)) if v.size else math.nan
    return row


def worst_baseline_mean(df, baselines) -> float:
    """The family's largest mean path error among the baselines, over their finished runs (NaN if none)."""
    means = []
    for b in baselines:
        e = path_errors(df[df["method"] == b])
        e = e[np.isfinite(e)]
        if e.size:
            means.append(float(e.mean()))
    return max(means) if means else math.nan


def reached_times(g, duration: float) -> np.ndarray:
    """(runs, targets): when each run entered each target for good (TARGET_KEYS), or inf where it never did,
    failed, or entered less than DWELL_S (or a tenth of the run) before the end: censored, since a run that
    is inside only for its last seconds has not shown that it stays."""
    t = g[list(TARGET_KEYS)].to_numpy(dtype=float)
    return np.where(t <= duration - min(DWELL_S, DWELL_SHARE * duration), t, np.inf)


def _ecdf(fam, g) -> list[float]:
    grid = np.linspace(0.0, fam.study.scenario.duration, ECDF_POINTS)
    return agg.reached_fraction(reached_times(g, fam.study.scenario.duration), grid).tolist()


def build(suite, families_runs) -> dict[str, Any]:
    """The scoreboard (plain data, non-finite numbers kept as floats) of a suite from [(family, runs table)]."""
    methods = [m.name for m in suite.methods]
    rows, fam_info, common = [], [], []
    for fam, df in families_runs:
        ran = [m.name for m in fam.study.methods]
        w = worst_baseline_mean(df, suite.baselines)
        for name in ran:
            rows.append(_method_row(fam, name, df[df["method"] == name], w, fam.study.seed))
        fam_info.append(
            {
                "name": fam.name,
                "group": fam.group,
                "scenario": fam.study.scenario.name,
                "description": fam.study.description,
                "runs": fam.study.runs,
                "seed": fam.study.seed,
                "duration": fam.study.scenario.duration,
                "methods": ran,
                "excluded": [{"method": m, "why": why} for m, why in fam.excluded],
                "worst_baseline_mean": w,
                "ecdf": {name: _ecdf(fam, df[df["method"] == name]) for name in ran},
            }
        )
        if len(ran) == len(methods) and w > 0:
            common.append((fam, _paired_matrix(df, methods, path_errors), w))
    return {
        "schema": SCHEMA_ID,
        "auvbench_version": __version__,
        "suite": suite.name,
        "description": suite.description,
        "suite_hash": suite.hash,
        "draws_hash": suite.draws_hash,
        "seed": suite.seed,
        "baselines": list(suite.baselines),
        "methods": methods,
        "targets_m": list(TARGETS),
        "target_dwell_s": DWELL_S,
        "score": {
            "error": "path_rmse = sqrt(y_e_rmse^2 + z_e_rmse^2), inf for a failed run",
            "normalisation": "max(1 - e / w, -1), w the family's largest baseline mean path_rmse",
            "floor": agg.SCORE_FLOOR,
        },
        "families": fam_info,
        "rows": rows,
        **_across(suite, methods, common),
    }


def _aggregate(methods: list[str], common, seed: int) -> list[dict[str, Any]]:
    """Per method over the families ``common`` [(family, errors, w)]: the pooled failure rate (Wilson) and the
    IQM, mean and median of the normalised scores (stratified bootstrap). rliable's fourth aggregate, the
    optimality gap, is 1 - the mean here (no normalised score exceeds 1), so it is not stored twice."""
    aggregate = []
    for j, name in enumerate(methods):
        scores = [agg.normalised_scores(e[:, j], w) for _, e, w in common]
        failed = sum(int(np.sum(~np.isfinite(e[:, j]))) for _, e, _ in common)
        n = sum(e.shape[0] for _, e, _ in common)
        lo, hi = wilson(failed, n) if n else (math.nan, math.nan)
        entry = {"method": name, "families": len(common), "n": n, "failures": failed}
        entry.update(failure_rate=failed / n if n else math.nan, failure_rate_low=lo, failure_rate_high=hi)
        for stat in AGGREGATES:
            p, low, high = agg.stratified_bootstrap_ci(scores, agg.LOCATIONS[stat], reps=REPS, seed=seed)
            entry[f"score_{stat}"], entry[f"score_{stat}_low"], entry[f"score_{stat}_high"] = p, low, high
        aggregate.append(entry)
    return aggregate


def _across(suite, methods: list[str], common) -> dict[str, Any]:
    """The cross-family part: aggregate scores, failure rates, probability of improvement and profiles."""
    names = [fam.name for fam, _, _ in common]
    seed = suite.seed
    aggregate = _aggregate(methods, common, seed)
    by_plant = {
        plant: _aggregate(methods, part, seed)
        for plant, part in (
            ("ideal", [c for c in common if c[0].group not in REAL_VEHICLE_GROUPS]),
            ("real", [c for c in common if c[0].group in REAL_VEHICLE_GROUPS]),
        )
        if part
    }
    weights = agg.equal_family_weights([e.shape[0] for _, e, _ in common])

    def weighted_mean(x, axis=1):
        return x @ weights

    poi = []
    for a, name_a in enumerate(methods):
        row = []
        for b, _ in enumerate(methods):
            wins = [agg.wins(e[:, a], e[:, b]) for _, e, _ in common]
            row.append(list(agg.stratified_bootstrap_ci(wins, weighted_mean, reps=REPS, seed=seed)))
        poi.append({"method": name_a, "over": row})
    scores = {}
    for j, name in enumerate(methods):
        strata = [agg.normalised_scores(e[:, j], w) for _, e, w in common]
        fraction, low, high = agg.score_distribution(strata, reps=REPS, seed=seed)
        scores[name] = {"fraction": fraction.tolist(), "low": low.tolist(), "high": high.tolist()}
    errors = np.concatenate([e for _, e, _ in common]) if common else np.zeros((0, len(methods)))
    profile = agg.performance_profile(errors) if len(errors) else np.full((len(methods), agg.TAUS.size), np.nan)
    return {
        "common_families": names,
        "aggregate": aggregate,
        "aggregate_by_plant": by_plant,
        "poi": poi,
        "profiles": {"taus": agg.TAUS.tolist(), "curves": {m: profile[j].tolist() for j, m in enumerate(methods)}},
        "score_distributions": {"taus": agg.SCORE_TAUS.tolist(), "curves": scores},
    }


# --------------------------------------------------------------------------------------- writing


def to_json_data(obj):
    """The scoreboard with every non-finite number as null (JSON has no inf or NaN; the schema says null
    means undefined, or a target never reached)."""
    if isinstance(obj, dict):
        return {k: to_json_data(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_json_data(v) for v in obj]
    if isinstance(obj, float | np.floating):
        return float(obj) if math.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    return obj


def rows_frame(board: dict[str, Any]):
    """scoreboard.csv: one row per (family, method), then one per method over the common families."""
    import pandas as pd

    per_family = pd.DataFrame(board["rows"])
    across = pd.DataFrame(board["aggregate"]).assign(family="(common families)", group="all")
    return pd.concat([per_family, across], ignore_index=True)


def json_schema() -> dict[str, Any]:
    """The JSON Schema of scoreboard.json."""
    num = {"type": ["number", "null"]}
    names = {"type": "array", "items": {"type": "string"}}
    ci = {"type": "array", "items": num, "minItems": 3, "maxItems": 3}  # [point, low, high]
    row = {
        "type": "object",
        "required": ["family", "group", "method", "n", "failures", *(f"{k}{e}" for k in SCORED for e in ENDS)],
        "properties": {"family": {"type": "string"}, "group": {"type": "string"}, "method": {"type": "string"}},
        "additionalProperties": {"type": ["number", "integer", "null"]},
    }
    aggregate = {
        "type": "array",
        "items": row | {"required": ["method", "n", "failures", *(f"{k}{e}" for k in SCORED for e in ENDS)]},
    }
    family = {
        "type": "object",
        "required": ["name", "group", "scenario", "runs", "seed", "methods", "excluded", "worst_baseline_mean"],
        "properties": {
            "name": {"type": "string"},
            "group": {"type": "string"},
            "scenario": {"type": "string"},
            "runs": {"type": "integer"},
            "seed": {"type": "integer"},
            "methods": {"type": "array", "items": {"type": "string"}},
            "excluded": {"type": "array", "items": {"type": "object"}},
            "worst_baseline_mean": num,
            "ecdf": {"type": "object", "additionalProperties": {"type": "array", "items": num}},
        },
    }
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "auvbench suite scoreboard",
        "type": "object",
        "required": [
            "schema",
            "auvbench_version",
            "suite",
            "description",
            "suite_hash",
            "draws_hash",
            "seed",
            "baselines",
            "methods",
            "targets_m",
            "families",
            "rows",
            "common_families",
            "aggregate",
            "poi",
            "profiles",
            "score_distributions",
        ],
        "properties": {
            "schema": {"const": SCHEMA_ID},
            "auvbench_version": {"type": "string"},
            "suite": {"type": "string"},
            "description": {"type": "string"},
            "suite_hash": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
            "draws_hash": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
            "seed": {"type": "integer"},
            "baselines": names,
            "methods": names | {"minItems": 1},
            "targets_m": {"type": "array", "items": {"type": "number"}},
            "families": {"type": "array", "items": family, "minItems": 1},
            "rows": {"type": "array", "items": row},
            "common_families": names,
            "aggregate": aggregate,
            "aggregate_by_plant": {"type": "object", "additionalProperties": aggregate},
            "poi": {
                "type": "array",
                "items": {
                    "type": "object",
                    "required": ["method", "over"],
                    "properties": {"method": {"type": "string"}, "over": {"type": "array", "items": ci}},
                },
            },
            "profiles": {
                "type": "object",
                "required": ["taus", "curves"],
                "properties": {
                    "taus": {"type": "array", "items": {"type": "number"}},
                    "curves": {"type": "object", "additionalProperties": {"type": "array", "items": num}},
                },
            },
            "score_distributions": {
                "type": "object",
                "required": ["taus", "curves"],
                "properties": {
                    "taus": {"type": "array", "items": {"type": "number"}},
                    "curves": {
                        "type": "object",
                        "additionalProperties": {
                            "type": "object",
                            "required": ["fraction", "low", "high"],
                            "additionalProperties": {"type": "array", "items": num},
                        },
                    },
                },
            },
        },
    }


def read_scoreboard(path) -> dict[str, Any]:
    """A scoreboard.json (its path, or the folder holding it), checked against json_schema() and for the
    agreements a schema cannot state (every row's family and method declared, one probability of
    improvement per method pair, one profile per method); a one-line ResultsError naming the field if not."""
    path = Path(path)
    if path.is_dir():
        path = path / "scoreboard.json"
    board = read_json(path, json_schema(), "scoreboard")
    problem = _disagreement(board)
    if problem:
        raise ResultsError(f"{path}: not a scoreboard: {problem}")
    return board


def _disagreement(board: dict[str, Any]) -> str | None:
    methods, families = board["methods"], {f["name"] for f in board["families"]}
    parts = [("rows", board["rows"]), ("aggregate", board["aggregate"])]
    parts += [(f"aggregate_by_plant.{k}", v) for k, v in board.get("aggregate_by_plant", {}).items()]
    for key, items in parts:
        for i, r in enumerate(items):
            if r["method"] not in methods:
                return f"{key}[{i}].method: {r['method']!r} is not one of the scoreboard's methods"
            if key == "rows" and r["family"] not in families:
                return f"rows[{i}].family: {r['family']!r} is not one of the scoreboard's families"
    for i, r in enumerate(board["poi"]):
        if r["method"] not in methods or len(r["over"]) != len(methods):
            return f"poi[{i}]: expected one interval per method for one of the methods"
    for key in ("profiles", "score_distributions"):
        for m in board[key]["curves"]:
            if m not in methods:
                return f"{key}.curves.{m}: not one of the scoreboard's methods"
    if len(set(methods)) != len(methods):
        return "methods: a method is listed twice"
    return None


# --------------------------------------------------------------------------------------- comparing

#: The statistics `auvbench suite --compare` judges: (row key prefix, what it is).
COMPARED = (
    ("score_iqm", "IQM normalised score"),
    ("path_rmse_iqm", "IQM path error (m)"),
    ("y_e_rmse_iqm", "IQM y_e RMSE (m)"),
    ("z_e_rmse_iqm", "IQM z_e RMSE (m)"),
    ("failure_rate", "failure rate"),
)


def compare(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    """Every (family or the common families, method, statistic) the two scoreboards share, judged: identical,
    within noise (the two 95 % intervals overlap) or significant (they do not: a conservative test, about
    p < 0.006 for two independent normal estimates). Also whether the suites (methods included), the draws
    and the versions are the same."""

    def keyed(board):
        out = {(r["family"], r["method"]): r for r in board["rows"]}
        out.update({("(common families)", r["method"]): r for r in board["aggregate"]})
        return out

    ra, rb = keyed(a), keyed(b)
    found = []
    for key in (k for k in ra if k in rb):
        for stat, what in COMPARED:
            pa = [ra[key].get(stat), ra[key].get(f"{stat}_low"), ra[key].get(f"{stat}_high")]
            pb = [rb[key].get(stat), rb[key].get(f"{stat}_low"), rb[key].get(f"{stat}_high")]
            if pa[0] is None or pb[0] is None:
                continue
            if pa == pb:
                verdict = "identical"
            elif None in pa[1:] or None in pb[1:] or pa[2] >= pb[1] and pb[2] >= pa[1]:
                verdict = "within noise"
            else:
                verdict = "significant"
            found.append({"family": key[0], "method": key[1], "statistic": what, "a": pa, "b": pb, "verdict": verdict})
    return {
        "same_suite": a.get("suite_hash") == b.get("suite_hash"),
        "same_draws": a.get("draws_hash") == b.get("draws_hash"),
        "versions": (a.get("auvbench_version"), b.get("auvbench_version")),
        "suites": (a.get("suite"), b.get("suite")),
        "only_in_a": sorted(f"{f}/{m}" for f, m in set(ra) - set(rb)),
        "only_in_b": sorted(f"{f}/{m}" for f, m in set(rb) - set(ra)),
        "differences": found,
    }
