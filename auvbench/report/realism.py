"""'Does the ranking survive a real vehicle?': the realistic cases beside the ideal ones.

A stored case is *realistic* when its scenario routes the commands through the vehicle's propeller and fins
(``actuators: vehicle``), samples the controller (``control:``) or adds navigation errors (``sensors:``); a
realistic case named ``realistic-<case>`` is compared with ``<case>`` when that is stored too. The section
reads what `make run` leaves (see the Makefile): the realistic runs, the Monte Carlo studies and sweeps of the
realistic scenarios under studies/, and the tuning under realism in realism/tuned/ (`make tune`). Every number is read
from those files or computed from the stored configurations (the feasibility numbers,
:mod:`auvbench.model.feasibility`).

Unlike the ideal claims, a failure counts here: a method that fails a draw its rival survives loses that
draw (:class:`auvbench.report.evidence.Cell` with ``failed_loses``), and a method whose nominal run fails
cannot have the smallest error.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label, short_label
from auvbench.core.jsonfile import read_json, reading
from auvbench.model.paper import INDICATORS, PAPER_METHODS, PROPOSED, ordered
from auvbench.report.antiwindup import PROJECTED, remedy_sentence
from auvbench.report.captions import study_message
from auvbench.report.claims import HELD, NOT_HELD, TIE, judge
from auvbench.report.evidence import Cell, Study, read_study
from auvbench.report.factors import factor_blocks
from auvbench.report.sweeps import sweep_blocks
from auvbench.report.tables import stored_metrics
from auvbench.report.tuning import mean_ci, ranking_lines
from auvbench.runs.results import read_manifest

PREFIX = "realistic-"
TITLE = "Does the ranking survive a real vehicle?"
KEYS = ("y_e_rmse", "z_e_rmse")
#: Where `make tune` puts the tuning under realism (`auvbench tune --out <results>/realism`).
TUNED = Path("realism") / "tuned" / "summary.json"


def is_realistic(scenario_config: dict[str, Any]) -> bool:
    return (
        scenario_config.get("actuators") == "vehicle"
        or bool(scenario_config.get("control"))
        or bool(scenario_config.get("sensors"))
    )


def plant_model(scenario_config: dict[str, Any]) -> str:
    """The simulated vehicle's model of a stored run (plants.PLANTS): table1 unless its vehicle file says."""
    return scenario_config["vehicle"].get("model", "table1")


def realistic_cases(out: Path) -> list[tuple[str, str | None]]:
    """(realistic case, its ideal counterpart or None) for every stored realistic case of the Table 1 vehicle
    (other plants have their own section)."""
    cases, methods, by_key = stored_metrics(out)
    found = []
    for case in cases:
        method = next(m for m in methods if (case, m) in by_key)
        config = read_manifest(out, case, method)["scenario_config"]
        if is_realistic(config) and plant_model(config) == "table1":
            ideal = case[len(PREFIX) :] if case.startswith(PREFIX) else None
            found.append((case, ideal if ideal in cases else None))
    return found


def finished_studies(out: Path, kind: str) -> dict[str, Study]:
    """Per scenario, the largest finished study of this kind (montecarlo or sweep) stored under out."""
    found: dict[str, Study] = {}
    for path in sorted(Path(out).glob(f"studies/*/{kind}-*/study.json")):
        study = read_study(out, path)
        if study is not None and (study.scenario not in found or found[study.scenario].runs < study.runs):
            found[study.scenario] = study
    return found


def run_status(rec: dict[str, Any] | None) -> str:
    """What a run came to: when and why it failed, or "finished" (its status, not a verdict on its errors)."""
    if rec is None:
        return "-"
    return f"failed at {rec['t_diverged']:.1f} s ({rec['failure']})" if rec.get("diverged") else "finished"


def metric_value(rec: dict[str, Any] | None, key: str, fmt: str = ".4f") -> str:
    if rec is None:
        return "-"
    if rec.get("diverged"):
        return "failed"
    return format(rec[key], fmt)


def _feasibility(out: Path, case: str, method: str) -> list[str]:
    """The tightest turn of the case's path against the fins' authority, in sentences."""
    from auvbench.model.actuators import fins_model
    from auvbench.model.actuators.fins import propeller_rpm_for
    from auvbench.model.feasibility import fin_authority, steady_turn, tightest_turn
    from auvbench.model.vehicle import TABLE1_FIELDS, make_vehicle

    sc = read_manifest(out, case, method)["scenario_config"]
    veh_cfg = sc["vehicle"]
    if "actuators" not in veh_cfg:
        return []
    veh = make_vehicle(**{k: veh_cfg[k] for k in TABLE1_FIELDS})
    fins = fins_model(veh_cfg["actuators"])
    path, speed, u0 = sc["path"], 1.8, sc["initial"]["u_r"]
    kappa, r = tightest_turn(path["type"], path, path["s_range"], speed)
    damping_only = -(veh_cfg["N_r"] + veh_cfg["N_rr"] * abs(r)) * r
    v, n_free, _ = steady_turn(veh, speed, r)
    v_f, n_fin, delta = steady_turn(veh, speed, r, fins)
    n_max = {u: fin_authority(fins, u)[0] for u in (speed, 1.0, u0)}
    drag = -(veh_cfg["X_u"] * speed + veh_cfg["X_uu"] * speed * speed)
    rpm = propeller_rpm_for(fins, drag, speed)
    limit = math.degrees(min(fins.max_r, fins.stall_r))
    verdict = "within" if abs(math.degrees(delta)) <= limit else "beyond"
    return [
        f"the path's tightest bend has curvature {kappa:.3f} 1/m (radius {1 / kappa:.1f} m); at "
        f"{speed:g} m/s it asks for a yaw rate of {r:.3f} rad/s.",
        f"Holding that turn takes {damping_only:.1f} N m of yaw moment against the yaw damping alone, but "
        f"the hull sideslips in a turn (v = {v:.2f} m/s) and the Munk moment of that sideslip helps: "
        f"{n_free:.1f} N m as a pure moment, or {n_fin:.1f} N m from the rudder, whose own sway force adds "
        f"to the sideslip, at a deflection of {math.degrees(delta):.1f} deg ({verdict} its {limit:g} deg).",
        f"The rudder gives at most {n_max[speed]:.1f} N m at {speed:g} m/s, {n_max[1.0]:.1f} N m at 1 m/s and "
        f"{n_max[u0]:.2f} N m at the initial u_r = {u0:g} m/s: the start-up turn onto the path is out of reach "
        "of every method, and only the speed the propeller builds in the first seconds gives the fins a grip.",
        f"The hull's drag at {speed:g} m/s is {drag:.1f} N, which takes {rpm:.0f} rpm of the "
        f"{fins.max_rpm:.0f}-rpm propeller.",
    ]


def _nominal_table(out: Path, case: str, ideal: str | None, by_key):
    import pandas as pd

    rows = []
    methods = ordered({m for c, m in by_key if c == case})
    for m in methods:
        real, base = by_key.get((case, m)), by_key.get((ideal, m)) if ideal else None
        row = {"method": method_label(m)}
        for key in KEYS:
            row[f"{key} ideal"] = metric_value(base, key)
            row[f"{key} realistic"] = metric_value(real, key)
        row["realistic run"] = run_status(real)
        if real and not real.get("diverged") and real.get("sat_stern") is not None:
            row["saturated: prop / stern / rudder"] = (
                f"{real['sat_prop']:.0%} / {real['sat_stern']:.0%} / {real['sat_rudder']:.0%}"
            )
            row["fin travel stern / rudder (rad)"] = f"{real['travel_stern']:.1f} / {real['travel_rudder']:.1f}"
        rows.append(row)
    return pd.DataFrame(rows).fillna("-")


def _windup(out: Path, case: str, by_key) -> str | None:
    """Why the ALOS methods fail, from their stored trajectories: how far their estimates wound up."""
    from auvbench.runs.results import read_trajectory

    parts = []
    for m in ordered({m for c, m in by_key if c == case}):
        rec = by_key[case, m]
        if not rec.get("diverged"):
            continue
        df = read_trajectory(out, case, m)
        if "alpha_hat" not in df or df["alpha_hat"].abs().max() == 0.0:
            continue
        parts.append(
            f"{short_label(m)} fails at {rec['t_diverged']:.1f} s with |alpha_hat| up to "
            f"{df['alpha_hat'].abs().max():.1f} "
            f"rad and |beta_hat| up to {df['beta_hat'].abs().max():.1f} rad (the true |alpha| at most "
            f"{df['alpha'].abs().max():.2f}, |beta| {df['beta'].abs().max():.2f} rad), its stern planes at their "
            f"limit {df['sat_stern'].mean():.0%} of the time"
        )
    if not parts:
        return None
    return (
        "; ".join(parts)
        + ". The ALOS estimates of eq. (16) integrate without bound while the fins cannot correct the errors "
        "(nothing bounds them in the paper's law), and the desired pitch they feed runs away."
    )


def ranking(by_key, case: str, key: str) -> str:
    """Best first; failed runs last, marked."""
    recs = {m: by_key[case, m] for m in ordered({m for c, m in by_key if c == case})}
    ok = sorted((m for m, r in recs.items() if not r.get("diverged")), key=lambda m: recs[m][key])
    failed = [f"{short_label(m)} (failed)" for m, r in recs.items() if r.get("diverged")]
    return " < ".join([short_label(m) for m in ok] + failed)


def study_table(study: Study, ideal: Study | None, label: str = "realistic"):
    """Per method: failure rate and mean [CI] of each key, the study's (headed ``label``) beside the ideal one's
    when that exists."""
    import pandas as pd

    rows = []
    for m in study.methods:
        row = {"method": method_label(m)}
        for column, st in (("ideal", ideal), (label, study)):
            if st is None or m not in st.methods:
                continue
            s = st.summary
            s = s[(s["method"] == m) & (s["point"] == 0)]
            for key in KEYS:
                r = s[s["metric"] == key].iloc[0]
                row[f"{key} {column}"] = mean_ci(r, 3)
            r = s[s["metric"] == KEYS[0]].iloc[0]
            row[f"failed {column}"] = (
                f"{r['failure_rate']:.0%} [{r['failure_rate_ci_low']:.0%}, {r['failure_rate_ci_high']:.0%}]"
            )
        rows.append(row)
    return pd.DataFrame(rows)


def judged_claims(by_key, case: str, study: Study | None) -> list[dict[str, Any]]:
    """'IV has the smallest ...' on the realistic case, failures counting."""
    rows = []
    recs = {m: by_key.get((case, m)) for m in PAPER_METHODS}
    if any(r is None for r in recs.values()):
        return rows
    for key, lab in INDICATORS:
        claim = f"{case}: the proposed method (IV) has the smallest {lab}"
        if study is not None and set(PAPER_METHODS) <= set(study.methods):
            cell = Cell(case, key, {}, study, failed_loses=True)
            verdict, evidence = judge(cell, [(PROPOSED, m) for m in PAPER_METHODS if m != PROPOSED])
            judged = cell.judged_by + "; a failed draw loses to a survivor"
        elif recs[PROPOSED].get("diverged"):
            verdict, evidence, judged = NOT_HELD, f"IV's run {run_status(recs[PROPOSED])}", "nominal run"
        else:
            alive = {m: r[key] for m, r in recs.items() if not r.get("diverged")}
            cell = Cell(case, key, alive)
            verdict, evidence = judge(cell, [(PROPOSED, m) for m in alive if m != PROPOSED])
            judged = cell.judged_by + "; failed methods lose"
        rows.append({"verdict": verdict, "claim": claim, "evidence": evidence, "judged by": judged})
    return rows


def tuned_blocks(out: Path, where: Path = TUNED, title: str = "Gains tuned under realism") -> list[tuple[str, Any]]:
    """The held-out table and rankings of an equal-budget tuning stored at <out>/<where> (summary.json); a
    missing key or wrong shape in it is that file's damage, in one line."""
    path = Path(out) / where
    if not path.is_file():
        return []
    with reading(path, "tuning summary"):
        return _tuned_table(read_json(path, {"type": "object"}, "tuning summary"), where, title)


def _tuned_table(t: dict[str, Any], where: Path, title: str) -> list[tuple[str, Any]]:
    import pandas as pd

    h = t.get("heldout")
    if not h:
        return []
    rows = []
    for name, st in h["stats"].items():
        row = {"method": method_label(name)}
        for key in KEYS:
            row[key] = mean_ci(st[key], 3)
        row["failed"] = f"{st[KEYS[0]]['failure_rate']:.0%}"
        rows.append(row)
    return [
        ("h3", title),
        (
            "p",
            f"The equal-budget tuner of the ideal study, on {t['study']}: the same {t['budget']} simulations per "
            f"method, the same objective; judged on {h['runs']} held-out draws (seed {h['seed']}), mean [95 % CI] "
            f"over the draws that did not fail (`{where.parent.as_posix()}/summary.md`).",
        ),
        ("table", pd.DataFrame(rows)),
        ("list", ranking_lines(h)),
    ]


def claims_blocks(claims: list[dict[str, Any]], title: str, where: str) -> list[tuple[str, Any]]:
    """A heading, the counts of each verdict and the table of the judged claims (nothing without claims)."""
    import pandas as pd

    if not claims:
        return []
    counts = {v: sum(c["verdict"] == v for c in claims) for v in (HELD, NOT_HELD, TIE)}
    text = f"{counts[HELD]} held, {counts[NOT_HELD]} did not hold, {counts[TIE]} are ties, of {len(claims)}"
    return [("h3", title), ("p", f"{where[0].upper()}{where[1:]}: {text} (a failed run or draw loses)."),
            ("table", pd.DataFrame(claims))]  # fmt: skip


def case_errors_image(case: str) -> tuple[str, Any]:
    """A realistic case's one figure in the report, its errors against time (its inputs, pitch and the rest
    are PNG files in its figures folder: near-identical from case to case, they would only lengthen the page)."""
    return ("image", (f"{case}/figures/errors.png", f"{case}: the errors x_e, y_e, z_e against time; its inputs, "
                      f"pitch and other figures are in `{case}/figures/`"))  # fmt: skip


def realism_blocks(out: Path) -> list[tuple[str, Any]]:
    """The section, or nothing when no realistic case is stored."""
    pairs = realistic_cases(out)
    if not pairs:
        return []
    _, _, by_key = stored_metrics(out)
    mc = finished_studies(out, "montecarlo")
    blocks: list[tuple[str, Any]] = [
        ("h2", TITLE),
        (
            "p",
            "The realistic cases run the paper's cases through the vehicle file's propeller and fins (the "
            "controllers' X, M, N commands allocated to rpm and deflections, with servo and rpm lags and limits; "
            "the observers fed what was achieved), with the controller sampled and a navigation solution with "
            "errors; see each scenario file. Failures are failures: a run that fails is not averaged away.",
        ),
    ]
    feas: dict[tuple, list[str]] = {}  # one account per (vehicle, path, start), naming its cases
    for case, _ in pairs:
        method = next(m for c, m in by_key if c == case)
        sc = read_manifest(out, case, method)["scenario_config"]
        key = json.dumps([sc["vehicle"], sc["path"], sc["initial"]], sort_keys=True)
        feas.setdefault(key, []).append(case)
    if feas:
        items = []
        for cases in feas.values():
            method = next(m for c, m in by_key if c == cases[0])
            items += [
                f"{', '.join(cases)}: {line}" if i == 0 else line
                for i, line in enumerate(_feasibility(out, cases[0], method))
            ]
        blocks += [("h3", "Can the vehicle follow the path?"), ("list", items)]
    claims: list[dict[str, Any]] = []
    for case, ideal in pairs:
        blocks.append(("h3", f"{case}: nominal runs" + (f" beside {ideal} (ideal vehicle)" if ideal else "")))
        blocks.append(("table", _nominal_table(out, case, ideal, by_key)))
        ranks = [f"{key}: realistic {ranking(by_key, case, key)}" for key in KEYS]
        if ideal:
            ranks = [f"{r}; ideal {ranking(by_key, ideal, k)}" for r, k in zip(ranks, KEYS, strict=True)]
        blocks.append(("list", ranks))
        why = _windup(out, case, by_key)
        if why:
            blocks.append(("p", why))
        study = mc.get(case)
        if study is not None:
            base = mc.get(ideal) if ideal else None
            blocks.append(
                (
                    "p",
                    f"Over the paired Monte Carlo draws of {study.name} ({study.runs} per method)"
                    + (f", beside {base.name} on the ideal vehicle" if base else "")
                    + f" (`{study.summary_link}`): mean [95 % CI] over the draws that did not fail, failure "
                    "rate [Wilson 95 %].",
                )
            )
            blocks.append(("table", study_table(study, base)))
            remedies = remedy_sentence(study)
            if remedies:
                blocks.append(("p", remedies))
            boxes = (study.folder / "figures" / "boxes.png").as_posix()
            blocks.append(("image", (boxes, f"{study.name}, box plots: {study_message(study)}")))
        claims += judged_claims(by_key, case, study)
        blocks += factor_blocks(out, case)
        blocks.append(case_errors_image(case))
    realistic = {c for c, _ in pairs}
    blocks += sweep_blocks(out, lambda name: name in realistic or name.startswith(PREFIX))
    blocks += tuned_blocks(out)
    blocks += claims_blocks(claims, "Which of the paper's claims survive", "on the realistic cases")
    return blocks


def _and(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def vehicle_sentence(by_key, cases: list[str], mc: dict[str, Study], vehicle: str) -> str:
    """What happened to the paper's four on a vehicle's cases, as a person would say it: which of them fail
    (nominal runs, and the share of a study's draws), which survivor has the smallest y_e RMSE where, and
    whether IV's projected anti-windup variant survives."""
    four = [m for m in PAPER_METHODS if all((c, m) in by_key for c in cases)]
    shares = []  # (study, failure share per method)
    for c in cases:
        study = mc.get(c)
        if study is not None:
            shares.append((study, study.failure_shares()))
    parts = []
    for m in four:
        k = sum(bool(by_key[c, m].get("diverged")) for c in cases)
        if k:
            n = "every nominal run" if k == len(cases) else f"{k} of {len(cases)} nominal runs"
            rates = [f"{share[m]:.0%} of the {st.runs} draws of {st.name}" for st, share in shares if m in share]
            parts.append(f"{short_label(m)} fails {n}" + (f" ({', '.join(rates)})" if rates else ""))
    text = f"On {vehicle} ({', '.join(cases)}) "
    text += _and(parts) if parts else "the paper's four finish every nominal run"
    failing = [m for m in four if all(by_key[c, m].get("diverged") for c in cases)]
    leaders: dict[str, list[str]] = {}
    for c in cases:
        alive = {m: by_key[c, m]["y_e_rmse"] for m in four if not by_key[c, m].get("diverged")}
        if alive:
            leaders.setdefault(short_label(min(alive, key=alive.get)), []).append(c)
    if leaders:
        text += "; of the survivors the smallest y_e RMSE is " + _and(
            [f"{m}'s on {_and(cs)}" for m, cs in leaders.items()]
        )
    runs = [by_key[c, PROJECTED] for c in cases if (c, PROJECTED) in by_key]
    if runs and PROPOSED in failing:
        survived = sum(not r.get("diverged") for r in runs)
        text += f"; IV with the projected anti-windup remedy finishes {survived} of its {len(runs)}"
    return text


def realism_finding(out: Path) -> str | None:
    """One sentence for the report's findings: what became of the paper's four on the realistic cases."""
    pairs = realistic_cases(out)
    if not pairs:
        return None
    _, _, by_key = stored_metrics(out)
    ideal = sorted({i for _, i in pairs if i})
    text = vehicle_sentence(
        by_key, [c for c, _ in pairs], finished_studies(out, "montecarlo"), "the realistic Table 1 vehicle"
    )
    if ideal:
        best = _and([f"{ranking(by_key, i, 'y_e_rmse').split(' < ')[0]} on {i}" for i in ideal])
        text += f" (on the ideal vehicle the smallest is {best})"
    slug_ = TITLE.lower().replace(" ", "-").replace("?", "")
    return text + f" ([real vehicle](#{slug_}))."
