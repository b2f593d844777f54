"""The benchmark runs end to end in its quick mode and writes its record (speed itself is never asserted)."""

import json

from auvbench.cli.bench import cold_compile, main, stats


def test_stats_median_min_max():
    assert stats([3.0, 1.0, 2.0]) == {"median": 2.0, "min": 1.0, "max": 3.0, "n": 3}


def test_cold_compile_runs_its_setup_in_the_same_empty_cache(tmp_path):
    """``before`` runs in the cold cache folder first: here it leaves a file that ``code`` requires."""
    before = "import os, pathlib; pathlib.Path(os.environ['AUVBENCH_CACHE_DIR'], 'mark').touch()"
    code = "import os, pathlib; assert pathlib.Path(os.environ['AUVBENCH_CACHE_DIR'], 'mark').is_file()"
    out = cold_compile(2, code, before)
    assert out["n"] == 2 and out["warm_process_median"] > 0.0


def test_quick_bench_writes_its_record(tmp_path, capsys, lanes_compiled, vector_env_compiled):
    main(["--quick", "--out", str(tmp_path)])
    doc = json.loads((tmp_path / "bench-quick.json").read_text())
    for key in (
        "us_per_rk4_step",
        "scaling",
        "memory",
        "study_8_runs_s",
        "quick_suite_s",
        "batch_compiled",
        "batch_interpreted",
        "compiled_over_interpreted",
        "startup_s",
        "cores",
        "lanes_us_per_step",
        "lanes_first_call",
        "batch_lanes",
        "search_generation_sims_per_s",
        "vecmath_worst_ulp",
        "vecmath_worst_ulp_fused",
        "robustness_study",
        "contenders_us_per_step",
        "targets",
    ):
        assert key in doc
    assert set(doc["contenders_us_per_step"]) == {"alos3d-bs", "alos3d-smc", "ilos-smc"}
    assert set(doc["gym_env_steps_per_s"]) == {"realistic-case2", "remus-case2"}  # gymnasium: a dev dependency
    assert all(v["median"] > 0 for v in doc["gym_env_steps_per_s"].values())
    assert set(doc["gym_vector_env_steps_per_s"]) == {"8", "64"}
    assert all(v["median"] > 0 for v in doc["gym_vector_env_steps_per_s"].values())
    assert set(doc["us_per_rk4_step"]) == {"alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc"}
    assert set(doc["lanes_us_per_step"]) == set(doc["us_per_rk4_step"])
    assert all(0.0 <= ulp <= 2.0 for ulp in doc["vecmath_worst_ulp"].values())
    assert all(0.0 <= ulp <= 2.0 for ulp in doc["vecmath_worst_ulp_fused"].values())
    search = doc["search_generation_sims_per_s"]
    assert search["scalar"]["simulations"] == search["lanes"]["simulations"] == 16 * 4
    assert search["lanes"]["median"] > 0 and search["scalar"]["median"] > 0
    assert doc["memory"]["stored_rows"] == 3001
    assert doc["robustness_study"]["simulations"] == 4 * 8 and doc["robustness_study"]["median"] > 0
    targets = doc["targets"]  # each figure beside its target (the quick mode has no cold compile)
    assert {"us_per_rk4_step", "study_8_runs_s", "robustness_study", "gym_vector_env_steps_per_s"} <= set(targets)
    assert all(isinstance(t["met"], bool) and t["target"][:2] in ("<=", ">=") for t in targets.values())
    printed = capsys.readouterr().out
    assert "us/RK4 step" in printed and "against the targets" in printed


def test_a_figure_is_met_on_the_right_side_of_its_target():
    from auvbench.cli.bench import against_targets

    doc = {
        "us_per_rk4_step": {"a": {"median": 1.2}, "b": {"median": 1.4}},  # the worst method counts
        "study_8_runs_s": {"median": 1.5},
        "robustness_study": {"median": 151.0},
        "gym_vector_env_steps_per_s": {"8": {"median": 90000.0}, "64": {"median": 40000.0}},  # 64 envs count
    }
    t = against_targets(doc)
    assert t["gym_vector_env_steps_per_s"]["value"] == 40000.0 and not t["gym_vector_env_steps_per_s"]["met"]
    assert "gym_vector_env_steps_per_s" not in against_targets({"gym_vector_env_steps_per_s": {}})
    assert t["us_per_rk4_step"] == {**t["us_per_rk4_step"], "value": 1.4, "met": False}
    assert t["study_8_runs_s"]["met"] and t["robustness_study"]["met"]
    assert "cold_compile_s" not in t  # not measured: not shown
    cal = {"cells_within_15pct": 25, "cells": 32, "orderings_kept": 8, "orderings": 8}
    assert against_targets({"calibration": cal})["calibration"]["met"]
    assert not against_targets({"calibration": {**cal, "orderings_kept": 7}})["calibration"]["met"]  # an ordering lost
    assert not against_targets({"calibration": {**cal, "cells_within_15pct": 24}})["calibration"]["met"]
    assert "calibration" not in against_targets({"calibration": {}})  # no calibration beside the record


def test_the_calibration_figure_is_read_from_make_calibrates_record(tmp_path):
    import json
    from pathlib import Path

    from auvbench.cli.bench import calibration_record

    committed = Path(__file__).resolve().parents[2] / "results" / "calibration.json"
    cal = json.loads(committed.read_text())
    rec = calibration_record(committed)
    assert rec["cells_within_15pct"] == cal["within"]["15%"] and rec["cells"] == 32
    assert rec["orderings_kept"] == sum(o["holds"] for o in cal["orderings"]) and rec["budget"] == cal["budget"]
    assert calibration_record(tmp_path / "calibration.json") == {}
