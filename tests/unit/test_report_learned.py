"""The learned policy's summary and report section, from a hand-made `train` summary."""

import json

from auvbench.report.learned import heldout_rows, learned_blocks, learned_finding, learned_markdown


def _stats(mean, failure_rate):
    s = {"mean": mean, "mean_ci_low": None if mean is None else mean - 0.1, "failure_rate": failure_rate}
    s["mean_ci_high"] = None if mean is None else mean + 0.1
    return s


def _summary():
    stats = {}
    for name, mean, failed in (("law", 0.5, 0.0), ("law-tuned", 0.3, 0.1), ("policy-s", 0.4, 0.0), ("gone", None, 1.0)):
        st = {m: _stats(mean, failed) for m in ("y_e_mae", "y_e_rmse", "z_e_mae", "z_e_rmse")}
        st["peak_N"] = {"median": 12.0}
        stats[name] = st
    rankings = {m: {"default": ["law", "law-tuned", "gone"], "tuned": ["policy-s"]} for m in ("y_e_rmse",)}
    return {
        "file": "results/learned/policy-s.yaml",
        "study": "s",
        "seed": 0,
        "population": 16,
        "generations": 3,
        "simulations": 2040,
        "provenance": {"trained_from": "policy", "training_draws": 4, "training_seed": 12},
        "initial": {"objective": 19.0},
        "training": {"objective": 6.0, "study": 5.0, "shortfall": 0.1},
        "heldout": {"runs": 200, "seed": 1012, "stats": stats, "rankings": rankings},
    }


def test_the_standing_counts_failures_before_the_mean():
    md = learned_markdown(_summary())
    # law-tuned has the lowest mean but failed 10 % of its draws: it stands behind both that never failed
    assert "law-tuned, policy-s, law" not in md  # not by the mean alone
    assert "policy-s, law, law-tuned, gone; policy-s stands 1 of 4; its y_e_rmse interval " in md
    assert "overlaps law's (the order between them is not established)." in md  # [0.3, 0.5] and [0.4, 0.6]
    apart = _summary()
    apart["heldout"]["stats"]["law"]["y_e_rmse"] = _stats(0.7, 0.0)  # [0.6, 0.8]: no overlap with [0.3, 0.5]
    assert "stands 1 of 4." in learned_markdown(apart)
    assert "| gone | all failed | all failed | all failed | all failed | 100.0% | 12 |" in md


def test_heldout_rows_have_one_row_per_method_and_no_nan():
    rows = heldout_rows(_summary()["heldout"])
    assert [r["method"] for r in rows] == ["law", "law-tuned", "policy-s", "gone"]
    assert not any("nan" in v.lower() for r in rows for v in r.values())


def test_report_section_reads_the_committed_summaries(tmp_path):
    assert learned_blocks(tmp_path) == [] and learned_finding(tmp_path) is None  # nothing stored: no section
    folder = tmp_path / "learned"
    folder.mkdir()
    (folder / "policy-s-summary.json").write_text(json.dumps(_summary()))
    (folder / "policy-s-curve.png").write_bytes(b"png")
    (folder / "policy-s-curve.csv").write_text("generation,simulations,mean,best_direction\n0,68,19,18\n1,136,17,16\n")
    blocks = learned_blocks(tmp_path)
    kinds = [k for k, _ in blocks]
    assert (
        kinds[0] == "h2"
        and "table" in kinds
        and ("image", ("learned/policy-s-curve.png", "policy-s: the training objective by generation")) in blocks
    )
    assert any(k == "p" and "stands 1 of 4" in v for k, v in blocks)
    finding = learned_finding(tmp_path)
    assert finding.startswith(
        "on s the network trained with 2040 simulations stands 1 of 4 on 200 held-out draws by mean"
    )
    assert "the best other, law: 0.500 [0.400, 0.600], 0% failed; its y_e_rmse interval overlaps law's" in finding
    assert "make tune` gives each law its training objective was still 17.00 (from 19.00; 6.00 at the end)" in finding
