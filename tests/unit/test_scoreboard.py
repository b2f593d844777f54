"""The scoreboard (auvbench.studies.scoreboard) on a hand-made runs table: every statistic checked by hand."""

import math
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from auvbench.studies import scoreboard
from auvbench.studies.scoreboard import build, compare, path_errors, to_json_data, worst_baseline_mean

INF = math.inf


def _runs():
    """One family, two runs, baselines b1 and b2 and a law. Path errors (sqrt(y^2 + z^2)): b1 5, 10; b2 1 and a
    failure; law 0, 15."""
    rows = [
        # run, method, diverged, y, z, t_within (0.5, 0.2, 0.1)
        (0, "b1", False, 3.0, 4.0, (0.0, 10.0, INF)),
        (0, "b2", False, 1.0, 0.0, (1.0, 2.0, 3.0)),
        (0, "law", False, 0.0, 0.0, (0.0, 0.0, 0.0)),
        (1, "b1", False, 6.0, 8.0, (INF, INF, INF)),
        (1, "b2", True, math.nan, math.nan, (INF, INF, INF)),
        (1, "law", False, 15.0, 0.0, (5.0, INF, INF)),
    ]
    out = []
    for run, method, failed, y, z, t in rows:
        out.append(
            {
                "point": 0,
                "run": run,
                "method": method,
                "diverged": failed,
                "y_e_rmse": y,
                "z_e_rmse": z,
                "y_e_mae": y / 2,
                "z_e_mae": z / 2,
                "peak_X": 10.0 * (run + 1),
                "peak_M": 1.0,
                "peak_N": 2.0,
                **dict(zip(scoreboard.TARGET_KEYS, t, strict=True)),
            }
        )
    return pd.DataFrame(out)


def _suite():
    methods = [SimpleNamespace(name=n) for n in ("b1", "b2", "law")]
    study = SimpleNamespace(
        methods=methods, scenario=SimpleNamespace(name="sc", duration=300.0), description="d", runs=2, seed=5
    )
    fam = SimpleNamespace(name="fam", group="g", study=study, excluded=())
    suite = SimpleNamespace(
        name="s",
        description="d",
        hash="0" * 64,
        draws_hash="1" * 64,
        seed=1,
        baselines=("b1", "b2"),
        methods=tuple(methods),
    )
    return suite, fam


@pytest.fixture(scope="module")
def board():
    suite, fam = _suite()
    return build(suite, [(fam, _runs())])


def test_path_errors_and_the_worst_baseline_mean():
    df = _runs()
    assert path_errors(df).tolist() == [5.0, 1.0, 0.0, 10.0, INF, 15.0]
    assert worst_baseline_mean(df, ("b1", "b2")) == pytest.approx(7.5)  # b1's mean; b2's finished mean is 1
    assert math.isnan(worst_baseline_mean(df[df["method"] == "law"], ("b1",)))


def test_family_rows_by_hand(board):
    rows = {r["method"]: r for r in board["rows"]}
    b1, b2, law = rows["b1"], rows["b2"], rows["law"]
    assert b1["y_e_rmse_mean"] == pytest.approx(4.5) and b1["y_e_rmse_median"] == pytest.approx(4.5)
    assert b1["path_rmse_cvar95"] == pytest.approx(10.0)  # the worst ceil(5 % of 2) = 1 run
    assert b1["score_mean"] == pytest.approx((1 / 3 - 1 / 3) / 2)
    assert b2["failures"] == 1 and b2["failure_rate"] == 0.5 and b2["path_rmse_mean"] == pytest.approx(1.0)
    assert b2["score_mean"] == pytest.approx((1 - 1 / 7.5 - 1.0) / 2)  # the failed run scores the floor
    assert law["score_mean"] == pytest.approx((1.0 - 1.0) / 2)  # 15 m is past twice w: floored at -1
    assert b1["reached_0.5"] == 0.5 and b1["reached_0.1"] == 0.0 and math.isinf(b1["median_t_0.5"])
    assert law["reached_0.5"] == 1.0 and law["median_t_0.5"] == pytest.approx(2.5)
    assert b1["peak_X_median"] == pytest.approx(15.0)
    assert b2["peak_X_median"] == pytest.approx(10.0)  # over the finished runs only
    assert math.isnan(b1["sat_rudder_mean"])  # no vehicle actuators in this table
    assert board["families"][0]["worst_baseline_mean"] == pytest.approx(7.5)


def test_probability_of_improvement_and_profiles_by_hand(board):
    names = board["methods"]
    poi = {row["method"]: dict(zip(names, row["over"], strict=True)) for row in board["poi"]}
    assert poi["law"]["b1"][0] == pytest.approx(0.5)  # wins draw 0 (0 < 5), loses draw 1 (15 > 10)
    assert poi["law"]["b2"][0] == pytest.approx(1.0)  # 0 < 1, and 15 beats a failure
    assert poi["b2"]["b1"][0] == pytest.approx(0.5)
    for a in names:
        for b in names:
            assert poi[a][b][0] + poi[b][a][0] == pytest.approx(1.0)
    taus = np.asarray(board["profiles"]["taus"])
    curves = board["profiles"]["curves"]
    at = {t: int(np.argmin(abs(taus - t))) for t in (1.0, 1.5)}
    # draw 0: the best is 0 (law), only a zero error is within it; draw 1: the best is 10 (b1), law 1.5x, b2 failed
    assert [curves[m][at[1.0]] for m in names] == [0.5, 0.0, 0.5]
    assert [curves[m][at[1.5]] for m in names] == [0.5, 0.0, 1.0]


def test_aggregate_over_the_common_families(board):
    agg = {a["method"]: a for a in board["aggregate"]}
    assert board["common_families"] == ["fam"]
    assert agg["b2"]["failures"] == 1 and agg["b2"]["n"] == 2
    assert agg["law"]["score_mean"] == pytest.approx(0.0)
    assert agg["b1"]["score_iqm"] == pytest.approx(0.0)  # two values: IQM trims none, the mean of 1/3 and -1/3


def test_json_data_has_no_non_finite_numbers(board):
    data = to_json_data(board)
    import json

    text = json.dumps(data, allow_nan=False)  # raises if an inf or NaN were left
    assert "null" in text


def test_compare_by_hand(board):
    a = to_json_data(board)
    assert {d["verdict"] for d in compare(a, a)["differences"]} == {"identical"}
    b = to_json_data(board)
    row = next(r for r in b["rows"] if r["method"] == "law")
    row["score_iqm"], row["score_iqm_low"], row["score_iqm_high"] = 5.0, 4.0, 6.0
    found = [d for d in compare(a, b)["differences"] if d["verdict"] == "significant"]
    assert [(d["family"], d["method"], d["statistic"]) for d in found] == [("fam", "law", "IQM normalised score")]
    row["score_iqm_low"] = -10.0  # the intervals now overlap
    assert not [d for d in compare(a, b)["differences"] if d["verdict"] == "significant"]


def test_the_median_and_the_split_between_ideal_plant_and_real_vehicle_families_by_hand():
    """Scores (w = 7.5): b1 1/3, -1/3; b2 13/15 and a failure (-1); law 1, -1. A second family of the same
    runs in a real-vehicle group: each part holds one family with the same statistics as the whole."""
    suite, fam = _suite()
    real = SimpleNamespace(name="fam2", group="realism", study=fam.study, excluded=())
    board = build(suite, [(fam, _runs()), (real, _runs())])
    whole = {a["method"]: a for a in board["aggregate"]}
    assert whole["b1"]["score_median"] == pytest.approx(0.0) and whole["law"]["score_median"] == pytest.approx(0.0)
    assert whole["b2"]["score_median"] == pytest.approx((13 / 15 - 1) / 2)
    assert sorted(board["aggregate_by_plant"]) == ["ideal", "real"]
    for part in board["aggregate_by_plant"].values():
        assert [a["families"] for a in part] == [1, 1, 1]
        for a in part:
            for key in ("score_mean", "score_median", "failure_rate"):
                assert a[key] == pytest.approx(whole[a["method"]][key])
    alone = build(suite, [(fam, _runs())])
    assert list(alone["aggregate_by_plant"]) == ["ideal"]  # no real-vehicle family: no such part


def test_a_target_entered_in_the_last_20_s_is_censored():
    """law enters the 0.5-m target at 0 s on draw 0 and at 285 s on draw 1 of a 300-s run: only the first counts
    (20 s of dwell); in a 100-s run the dwell is a tenth, 10 s, so 85 s would count."""
    suite, fam = _suite()
    runs = _runs()
    key = scoreboard.TARGET_KEYS[0]
    runs.loc[(runs["run"] == 1) & (runs["method"] == "law"), key] = 285.0
    law = next(r for r in build(suite, [(fam, runs)])["rows"] if r["method"] == "law")
    assert law["reached_0.5"] == 0.5 and law["median_t_0.5"] == INF
    t = scoreboard.reached_times(runs[runs["method"] == "law"], 300.0)[:, 0]
    assert list(t) == [0.0, INF]
    runs.loc[(runs["run"] == 1) & (runs["method"] == "law"), key] = 85.0
    assert list(scoreboard.reached_times(runs[runs["method"] == "law"], 100.0)[:, 0]) == [0.0, 85.0]
    assert build(suite, [(fam, runs)])["target_dwell_s"] == 20.0
