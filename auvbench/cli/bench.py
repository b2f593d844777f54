"""`make bench`: how fast the engine is, measured, never asserted. Writes results/bench.json.

Every figure is the median of several repeats, with the min and max, on this machine's cores:

- us per RK4 step per paper method (one warm 300 s case-2 run, the loop only);
- the cost of a run against its number of steps (1x, 2x, 4x);
- the 8-run study end to end (`auvbench run all --method all`, from process start to results written, warm);
- the quick suite end to end (`auvbench suite quick`: the four on 9 families x 2 draws, scoreboard and figures);
- the cold compile (an empty cache) of the first run;
- runs/s for a batch of perturbed case-2 runs on all cores, compiled and interpreted (AUVBENCH_JIT=0), and
  on the lanes engine (WIDTH runs side by side), with its us per step beside the scalar engine's, and what
  each half of it buys (our own math alone, the lanes layout alone, both);
- simulations/s of one generation of `auvbench tune` on all cores, on the scalar engine and on lanes;
- the worst error of our own elementary functions against libm, in ulp;
- the start-up of `auvbench --help` and `auvbench list`, and the memory a 300 s run allocates.

Usage: python -m auvbench.cli.bench [--repeats 5] [--batch 200] [--interpreted-runs 4] [--quick] [--out results]
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path

import numpy as np

from auvbench._version import __version__
from auvbench.config import load_method, load_scenario, load_study
from auvbench.core import jit
from auvbench.core.io import write_json
from auvbench.core.layout import N_STATES, PLANT_STATES, ix
from auvbench.core.metrics import from_accumulators
from auvbench.model.paper import PAPER_METHODS
from auvbench.runs.runner import prepare
from auvbench.sim import engine, vecmath
from auvbench.sim.soa import WIDTH
from auvbench.studies.batch import default_jobs

from .bench_gym import env_speed, vector_env_speed
from .bench_targets import against_targets


def stats(samples) -> dict[str, float]:
    a = np.asarray(samples, dtype=float)
    return {"median": float(np.median(a)), "min": float(a.min()), "max": float(a.max()), "n": int(a.size)}


def _inputs(case: str, method: str, overrides=None) -> engine.EngineInputs:
    return prepare(load_scenario(case, overrides), load_method(method))


def _time_simulate(inp: engine.EngineInputs) -> float:
    t0 = time.perf_counter()
    engine.simulate(inp)
    return time.perf_counter() - t0


def per_step(repeats: int) -> dict[str, dict[str, float]]:
    """us per RK4 step of a warm 300 s case-2 run, per method."""
    out = {}
    for method in PAPER_METHODS:
        inp = _inputs("case2", method)
        _time_simulate(inp)  # warm: compile or load the cache
        out[method] = stats([_time_simulate(inp) / inp.n_steps * 1e6 for _ in range(repeats)])
    return out


def realistic_per_step(repeats: int, scenario: str = "realistic-case2") -> dict[str, dict[str, float]]:
    """us per RK4 step of a warm run of ``scenario`` (realistic-case2: fins, 10 Hz control, sensors;
    remus-case2: the same on the 6-DOF REMUS 100) beside case 2's, per method; a run that fails is timed over
    the steps it took."""
    out = {}
    for method in PAPER_METHODS:
        ideal, real = _inputs("case2", method), _inputs(scenario, method)
        steps = _steps(real)  # warm, and how many steps it takes
        t_ideal = [_time_simulate(ideal) / ideal.n_steps * 1e6 for _ in range(repeats)]
        t_real = [_time_simulate(real) / steps * 1e6 for _ in range(repeats)]
        s, ideal_median = stats(t_real), stats(t_ideal)["median"]
        s.update(ideal_median=ideal_median, ratio=s["median"] / ideal_median, steps=steps)
        out[method] = s
    return out


#: The contenders of issue 28 and the scenario each is timed on, beside IV on the same scenario.
CONTENDERS = {"alos3d-bs": "case2", "alos3d-smc": "remus-case2", "ilos-smc": "remus-case2"}


def contenders_per_step(repeats: int) -> dict[str, dict[str, float]]:
    """us per RK4 step of each contender's warm run beside IV's (ndo-absc) on the same scenario."""
    out = {}
    for method, scenario in CONTENDERS.items():
        inp, iv = _inputs(scenario, method), _inputs(scenario, "ndo-absc")
        n = {id(x): _steps(x) for x in (inp, iv)}  # warm, and the steps each takes
        us = [stats([_time_simulate(x) / n[id(x)] * 1e6 for _ in range(repeats)]) for x in (inp, iv)]
        out[method] = {**us[0], "iv_median": us[1]["median"], "scenario": scenario}
    return out


def _steps(inp: engine.EngineInputs) -> int:
    """The steps a run takes (all, or up to its failure), from a warm-up run."""
    res = engine.simulate(inp)
    return inp.n_steps if res.status == engine.FAIL_NONE else max(1, round(res.t_fail / inp.dt))


def scaling(repeats: int) -> dict[str, dict[str, float]]:
    """Wall time of one run at 1x, 2x, 4x its steps (300, 600, 1200 s of case 2)."""
    out = {}
    for k in (1, 2, 4):
        inp = _inputs("case2", "ndo-absc", {"duration": 300.0 * k})
        _time_simulate(inp)
        s = stats([_time_simulate(inp) for _ in range(repeats)])
        s["us_per_step_median"] = s["median"] / inp.n_steps * 1e6
        out[f"{k}x ({inp.n_steps} steps)"] = s
    return out


def _wall(cmd: list[str], env=None) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def study_end_to_end(repeats: int) -> dict[str, float]:
    """`auvbench run all --method all` from process start to results written (warm cache)."""
    exe = shutil.which("auvbench") or "auvbench"
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [exe, "run", "all", "--method", "all", "--out", tmp]
        _wall(cmd)  # warm the cache
        return stats([_wall(cmd) for _ in range(repeats)])


def quick_suite(repeats: int, n: int | None = None) -> dict[str, float]:
    """`auvbench suite quick` (the four, 9 families x 2 draws) from process start to scoreboard written, warm
    cache, each repeat into an empty folder (nothing resumed)."""
    exe = shutil.which("auvbench") or "auvbench"
    extra = ["--n", str(n)] if n else []
    with tempfile.TemporaryDirectory() as tmp:
        _wall([exe, "suite", "quick", *extra, "--out", f"{tmp}/warm"])
        return stats([_wall([exe, "suite", "quick", *extra, "--out", f"{tmp}/{i}"]) for i in range(repeats)])


def robustness_study(repeats: int, n: int = 200) -> dict[str, float]:
    """`auvbench montecarlo robustness-case2 --n N` as a user types it (the default engine, all cores, warm
    cache, each repeat into an empty folder): simulations per second as the command reports them (its
    simulation stage), with the command's wall time beside."""
    exe = shutil.which("auvbench") or "auvbench"
    rates, walls = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(repeats + 1):  # the first warms the cache
            t0 = time.perf_counter()
            out = subprocess.run(
                [exe, "montecarlo", "robustness-case2", "--n", str(n), "--out", f"{tmp}/{i}"],
                check=False, capture_output=True, text=True,
            )  # fmt: skip
            wall = time.perf_counter() - t0
            m = re.search(r"(\d+) simulations in ([\d.]+) s", out.stdout + out.stderr)
            if m is None:
                raise SystemExit(f"bench: montecarlo robustness-case2 printed no rate: {out.stderr[-500:]}")
            if i:
                rates.append(int(m.group(1)) / float(m.group(2)))
                walls.append(wall)
    result = stats(rates)
    result["wall_s_median"] = float(np.median(walls))
    result["simulations"] = int(m.group(1))
    return result


_ONE_RUN = (
    "from auvbench.config import load_scenario, load_method; from auvbench.runs.runner import run; "
    "run(load_scenario('case2', {'duration': 1.0}), load_method('ndo-absc'))"
)
_ENGINE_WARM_UP = "from auvbench import api; api.warm_up()"
_LANES_WARM_UP = "from auvbench import api; api.warm_up_lanes()"


def calibration_record(path: Path) -> dict:
    """What the committed calibration (``make calibrate``: results/calibration.json) reaches — read, not
    measured here (the search takes ~12 minutes): cells within 15 % of Tables 2-3 and orderings kept."""
    if not path.is_file():
        return {}
    cal = json.loads(path.read_text())
    kept = sum(bool(o["holds"]) for o in cal["orderings"])
    return {"cells_within_15pct": int(cal["within"]["15%"]), "cells": int(cal["n_cells"]), "orderings_kept": kept,
            "orderings": len(cal["orderings"]), "budget": int(cal["budget"]), "source": str(path)}  # fmt: skip


def cold_compile(repeats: int, code: str = _ONE_RUN, before: str = "") -> dict[str, float]:
    """Time of ``code`` (a 1 s run) in a new process with an empty cache — into which ``before`` has run, if
    given (the scalar engine, for the lanes engine's compile) — minus the same with a warm cache."""
    cold, warm = [], []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as tmp:
            env = {**os.environ, "AUVBENCH_CACHE_DIR": tmp}
            if before:
                _wall([sys.executable, "-c", before], env)
            cold.append(_wall([sys.executable, "-c", code], env))
            warm.append(_wall([sys.executable, "-c", code], env))
    out = stats(np.array(cold) - np.median(warm))
    out["warm_process_median"] = float(np.median(warm))
    return out


@functools.lru_cache(maxsize=16)
def _batch_inputs(duration: float, method: str = "ndo-absc"):
    sc = load_scenario("case2", {"duration": duration})
    return sc, _inputs("case2", method, {"duration": duration})


def _perturbed_run(i: int, seed: int, duration: float = 300.0) -> float:
    """One case-2 run with seeded random currents, disturbances and start (the batch's unit of work).

    The configuration is read once per worker; each run draws its own factors from (seed, i).
    """
    res = engine.simulate(_perturbed_inputs(i, seed, duration))
    return from_accumulators(res.acc)["y_e_rmse"]


def _perturbed_inputs(i: int, seed: int, duration: float = 300.0, method: str = "ndo-absc") -> engine.EngineInputs:
    """The inputs of run i of the perturbed batch."""
    rng = np.random.default_rng([seed, i])
    sc, inp = _batch_inputs(duration, method)
    tab = inp.schedules._replace(term_a=inp.schedules.term_a * rng.uniform(0.5, 1.5, inp.schedules.term_a.shape))
    X0 = np.zeros(N_STATES)
    for j, name in enumerate(PLANT_STATES):
        X0[j] = sc.initial[name]
    X0[ix.x] += rng.normal(0.0, 1.0)
    X0[ix.y] += rng.normal(0.0, 1.0)
    X0[ix.psi] += rng.uniform(-0.2, 0.2)
    engine.initialise(X0, inp.problem, tab, inp.method)
    return inp._replace(X0=X0, schedules=tab, n_window=0)


def batch(n: int, jobs: int, duration: float = 300.0, seed: int = 1) -> float:
    """Wall time of n perturbed case-2 runs on `jobs` workers (threads compiled, processes interpreted)."""
    pool = ThreadPoolExecutor(jobs) if jit.ENABLED else ProcessPoolExecutor(jobs)
    with pool:
        warm = [1.0] * jobs  # 1 s runs: compile or load the cache, read the configuration, in every worker
        list(pool.map(_perturbed_run, range(jobs), [seed] * jobs, warm))
        list(pool.map(_perturbed_run, range(jobs), [seed] * jobs, [duration] * jobs))
        t0 = time.perf_counter()
        list(pool.map(_perturbed_run, range(n), [seed] * n, [duration] * n))
        return time.perf_counter() - t0


def batch_rate(n: int, jobs: int, repeats: int, duration: float = 300.0, timer=None) -> dict[str, float]:
    """runs/s of the batch, timed by ``timer`` (default :func:`batch`; :func:`lanes_batch` on lanes)."""
    walls = [(timer or batch)(n, jobs, duration) for _ in range(repeats)]
    out = stats([n / w for w in walls])
    out["runs"], out["jobs"], out["duration_s"], out["wall_s_median"] = n, jobs, duration, float(np.median(walls))
    return out


def lanes_batch(n: int, jobs: int, duration: float, seed: int = 1, loop=None) -> float:
    """Wall time of the same n perturbed runs on the lanes engine: blocks of WIDTH runs on `jobs` threads."""
    from auvbench.sim import lanes

    def block(first: int) -> None:
        lanes.simulate_lanes([_perturbed_inputs(i, seed, duration) for i in range(first, min(n, first + WIDTH))], loop)

    with ThreadPoolExecutor(jobs) as pool:
        list(pool.map(block, range(0, min(n, jobs * WIDTH), WIDTH)))  # warm: load the cache in the workers
        t0 = time.perf_counter()
        list(pool.map(block, range(0, n, WIDTH)))
        return time.perf_counter() - t0


def lanes_per_step(repeats: int, duration: float = 300.0) -> dict[str, dict[str, float]]:
    """us per RK4 step and run of a block of WIDTH perturbed case-2 runs on lanes, beside the scalar engine's
    on the same runs, per method."""
    from auvbench.sim import lanes

    out = {"first_call": {"cache_was_empty": not lanes.is_compiled()}}
    for method in PAPER_METHODS:
        inputs = [_perturbed_inputs(i, 1, duration, method) for i in range(WIDTH)]
        steps = inputs[0].n_steps * WIDTH
        out["first_call"].setdefault("seconds", _timed(lanes.simulate_lanes, inputs))  # compiles if the cache is empty
        t_lanes = [_timed(lanes.simulate_lanes, inputs) / steps * 1e6 for _ in range(repeats)]
        t_scalar = [sum(_time_simulate(inp) for inp in inputs) / steps * 1e6 for _ in range(repeats)]
        s = stats(t_lanes)
        s["scalar_median"] = float(np.median(t_scalar))
        s["speedup"] = s["scalar_median"] / s["median"]
        out[method] = s
    return out


def lanes_breakdown(repeats: int, duration: float = 300.0) -> dict[str, dict[str, float]]:
    """What each half of the lanes engine buys (ndo-absc, a block of WIDTH perturbed runs, us per run-step):
    the scalar engine; the scalar engine with our own math; the lanes layout with libm (not vectorised);
    both (the lanes engine). The two middle ones are compiled here only (once; cached)."""
    import math

    from auvbench.core import angles
    from auvbench.sim import lanes, vecmath

    inputs = [_perturbed_inputs(i, 1, duration) for i in range(WIDTH)]
    steps = inputs[0].n_steps * WIDTH
    own = jit.compile_loop(jit.variant(engine._simulate, {math: vecmath.MATH, angles.wrap: vecmath.wrap}, "_own"), True)
    libm = {k: v for k, v in lanes.REPLACE.items() if k not in (math, angles.wrap)}
    layout = lanes.build(libm, f"_layout{WIDTH}")
    ways = {
        "scalar": lambda: [engine.simulate(i) for i in inputs],
        "own_math_alone": lambda: [own(i, i.method) for i in inputs],
        "layout_alone": lambda: lanes.simulate_lanes(inputs, layout),
        "lanes": lambda: lanes.simulate_lanes(inputs),
    }
    out = {}
    for name, fn in ways.items():
        fn()  # warm (compile or load)
        out[name] = stats([_timed(fn) / steps * 1e6 for _ in range(repeats)])
    return out


def search_generation(repeats: int, duration: float = 300.0) -> dict[str, dict[str, float]]:
    """Simulations/s of one generation of ``auvbench tune`` (ndo-absc on tuning-case2: POPULATION points x
    its training draws, on every core through the search's own map), on the scalar engine and on lanes."""
    import dataclasses

    from auvbench.studies.tuning import POPULATION, CachedMap, TuningObjective, search_bounds

    study = load_study("tuning-case2")
    study = dataclasses.replace(study, scenario=load_scenario("case2", {"duration": duration}))
    method = load_method("ndo-absc")
    rng = np.random.default_rng(0)
    xs = [np.array([rng.uniform(lo, hi) for lo, hi in search_bounds(method)]) for _ in range(POPULATION)]
    sims = POPULATION * study.runs
    out = {}
    for engine_name in ("scalar", "lanes"):
        func = TuningObjective(study, method, engine_name)
        walls = []
        for _ in range(repeats + 1):  # the first one warms every worker up, untimed
            with tempfile.TemporaryDirectory() as tmp:
                mapper = CachedMap(Path(tmp) / "checkpoint.json", default_jobs(), False)
                t0 = time.perf_counter()
                mapper(func, xs)
                walls.append(time.perf_counter() - t0)
                mapper.close()
        out[engine_name] = {**stats([sims / w for w in walls[1:]]), "simulations": sims}
    out["lanes"]["speedup"] = out["lanes"]["median"] / out["scalar"]["median"]
    return out


def _timed(fn, *args) -> float:
    t0 = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t0


def interpreted_rate(n: int, jobs: int, repeats: int, duration: float = 300.0) -> dict[str, float]:
    """The same batch through the interpreted engine (a subprocess with AUVBENCH_JIT=0)."""
    code = (
        "import json; from auvbench.cli.bench import batch_rate; "
        f"print(json.dumps(batch_rate({n}, {jobs}, {repeats}, {duration})))"
    )
    env = {**os.environ, "AUVBENCH_JIT": "0"}
    done = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True, env=env)
    return json.loads(done.stdout.strip().splitlines()[-1])


def startup(repeats: int) -> dict[str, dict[str, float]]:
    exe = shutil.which("auvbench") or "auvbench"
    return {cmd: stats([_wall([exe, cmd]) for _ in range(repeats)]) for cmd in ("--help", "list")}


def memory() -> dict[str, float]:
    """Bytes a 300 s run keeps: its stored trajectory (the loop itself allocates a few small arrays)."""
    res = engine.simulate(_inputs("case2", "ndo-absc"))
    return {
        "stored_rows": int(res.n_stored),
        "allocated_MB": (res.t.nbytes + res.states.nbytes + res.signals.nbytes) / 1e6,
    }


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--batch", type=int, default=200)
    ap.add_argument("--interpreted-runs", type=int, default=4, help="runs of the batch timed interpreted")
    ap.add_argument("--quick", action="store_true", help="tiny sizes, no cold compile (checks the bench runs)")
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    if not jit.ENABLED:
        raise SystemExit("bench: run it compiled (unset AUVBENCH_JIT); it times the interpreted engine itself")
    reps, jobs, duration = args.repeats, default_jobs(), 300.0
    if args.quick:
        reps, args.batch, args.interpreted_runs, duration = 1, 4, 2, 2.0
    print(f"auvbench {__version__} bench on {jobs} core(s), {platform.processor() or platform.machine()}")
    doc = {
        "auvbench_version": __version__,
        "cores": jobs,
        "python": platform.python_version(),
        "repeats": reps,
        "note": "medians of the repeats, with min and max; speed is measured here, never asserted in a test",
    }
    doc["us_per_rk4_step"] = per_step(reps)
    for m, s in doc["us_per_rk4_step"].items():
        print(f"  {m:<11} {s['median']:.3f} us/RK4 step (min {s['min']:.3f}, max {s['max']:.3f})")
    doc["realistic_us_per_step"] = realistic_per_step(reps)
    for m, s in doc["realistic_us_per_step"].items():
        print(
            f"  {m:<11} realistic {s['median']:.3f} us/step beside ideal {s['ideal_median']:.3f} "
            f"({s['ratio']:.2f}x; {s['steps']} steps)"
        )
    doc["remus_us_per_step"] = realistic_per_step(reps, "remus-case2")
    for m, s in doc["remus_us_per_step"].items():
        print(
            f"  {m:<11} REMUS 100 {s['median']:.3f} us/step beside ideal {s['ideal_median']:.3f} "
            f"({s['ratio']:.2f}x; {s['steps']} steps)"
        )
    doc["contenders_us_per_step"] = contenders_per_step(reps)
    for m, s in doc["contenders_us_per_step"].items():
        print(f"  {m:<11} {s['scenario']} {s['median']:.3f} us/step beside IV's {s['iv_median']:.3f}")
    doc["scaling"] = scaling(reps)
    for k, s in doc["scaling"].items():
        print(f"  run at {k}: {s['median']:.4f} s, {s['us_per_step_median']:.3f} us/step")
    doc["memory"] = memory()
    print(f"  a 300 s run stores {doc['memory']['stored_rows']} rows in {doc['memory']['allocated_MB']:.2f} MB")
    doc["study_8_runs_s"] = study_end_to_end(1 if args.quick else reps)
    print(f"  auvbench run all --method all: {doc['study_8_runs_s']['median']:.2f} s end to end")
    doc["quick_suite_s"] = quick_suite(1 if args.quick else reps, 1 if args.quick else None)
    print(f"  auvbench suite quick: {doc['quick_suite_s']['median']:.2f} s end to end")
    if not args.quick:
        doc["cold_compile_s"] = cold_compile(reps)
        print(f"  cold compile: {doc['cold_compile_s']['median']:.1f} s")
        doc["cold_compile_lanes_s"] = cold_compile(reps, _LANES_WARM_UP, _ENGINE_WARM_UP)
        print(f"  cold compile of the lanes engine: {doc['cold_compile_lanes_s']['median']:.1f} s")
    doc["batch_compiled"] = batch_rate(args.batch, jobs, reps, duration)
    print(f"  batch of {args.batch} perturbed case-2 runs: {doc['batch_compiled']['median']:.1f} runs/s")
    doc["lanes_us_per_step"] = lanes_per_step(reps, duration)
    first = doc["lanes_us_per_step"].pop("first_call")
    doc["lanes_first_call"] = first
    print(f"  lanes engine, first call: {first['seconds']:.1f} s (empty cache: {first['cache_was_empty']})")
    for m, s in doc["lanes_us_per_step"].items():
        print(
            f"  {m:<11} lanes {s['median']:.3f} us/step per run beside scalar {s['scalar_median']:.3f} "
            f"({s['speedup']:.2f}x, {WIDTH} lanes)"
        )
    doc["batch_lanes"] = {**batch_rate(args.batch, jobs, reps, duration, lanes_batch), "lanes": WIDTH}
    print(f"  the same batch on lanes: {doc['batch_lanes']['median']:.1f} runs/s")
    if not args.quick:  # two more compiled loops (minutes): not in the quick check
        doc["lanes_breakdown_us_per_step"] = lanes_breakdown(reps, duration)
        parts = ", ".join(f"{k} {v['median']:.3f}" for k, v in doc["lanes_breakdown_us_per_step"].items())
        print(f"  what each half buys (us/step per run): {parts}")
    doc["search_generation_sims_per_s"] = search_generation(reps, duration)
    g = doc["search_generation_sims_per_s"]
    print(
        f"  a tune generation ({g['lanes']['simulations']} simulations): scalar {g['scalar']['median']:.1f}, "
        f"lanes {g['lanes']['median']:.1f} simulations/s ({g['lanes']['speedup']:.2f}x)"
    )
    doc["robustness_study"] = robustness_study(1 if args.quick else reps, 8 if args.quick else 200)
    r = doc["robustness_study"]
    print(f"  auvbench montecarlo robustness-case2: {r['median']:.1f} simulations/s ({r['simulations']} simulations, "
          f"{r['wall_s_median']:.1f} s end to end)")  # fmt: skip
    doc["vecmath_worst_ulp"] = vecmath.accuracy()
    doc["vecmath_worst_ulp_fused"] = vecmath.accuracy(fused=True)  # as the lanes engine compiles them
    print(f"  own math, worst error against libm (ulp): {doc['vecmath_worst_ulp']}; multiply-adds fused, as on lanes: "
          f"{doc['vecmath_worst_ulp_fused']}")  # fmt: skip
    doc["batch_interpreted"] = interpreted_rate(args.interpreted_runs, jobs, reps, duration)
    ratio = doc["batch_compiled"]["median"] / doc["batch_interpreted"]["median"]
    doc["compiled_over_interpreted"] = ratio
    print(
        f"  interpreted ({args.interpreted_runs} runs of the batch): "
        f"{doc['batch_interpreted']['median']:.3f} runs/s; compiled is {ratio:.0f}x faster"
    )
    doc["gym_env_steps_per_s"] = env_speed(reps, 300 if args.quick else 3000)
    rates = ", ".join(f"{k} {v['median']:.0f}" for k, v in doc["gym_env_steps_per_s"].items())
    print(f"  Gymnasium env, one at a time (steps/s): {rates or 'gymnasium not installed'}")
    doc["gym_vector_env_steps_per_s"] = vector_env_speed(reps, 30 if args.quick else 300)
    rates = ", ".join(f"{k} envs {v['median']:.0f}" for k, v in doc["gym_vector_env_steps_per_s"].items())
    print(f"  Gymnasium vector env (sub-environment steps/s): {rates or 'gymnasium not installed'}")
    doc["startup_s"] = startup(reps)
    for cmd, s in doc["startup_s"].items():
        print(f"  auvbench {cmd}: {s['median']:.2f} s")
    doc["calibration"] = calibration_record(args.out / "calibration.json")
    doc["targets"] = against_targets(doc)
    print("  against the targets of issues 27 and 29:")
    for t in doc["targets"].values():
        print(f"    {'met    ' if t['met'] else 'NOT met'} {t['value']:8.2f} (target {t['target']}) {t['what']}")
    path = args.out / ("bench-quick.json" if args.quick else "bench.json")
    write_json(path, doc)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
