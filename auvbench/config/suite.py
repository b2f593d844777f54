"""Suite files: scenario families (a scenario, its per-run draws, a run count, a group) and the baselines.

A suite becomes one :class:`~auvbench.config.study.Study` per family, so that it runs through the study
machinery (paired draws, chunks, resume, any executor). The methods are the suite's baselines followed by the
user's methods: the baselines always run, because the normalised scores are measured against them. A method
that cannot run a family's scenario at all (a python law under sampled control) is left out of that family,
with the reason, and the scoreboard says so.

Each family draws from its own seed, ``int(sha256("<suite seed>/<family name>")[:8], 16)``, so that families
are independent strata (the stratified bootstrap assumes it) and adding, removing or reordering families
leaves the draws of the others unchanged.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Any

from auvbench.config.files import check_name, locate
from auvbench.config.messages import validate
from auvbench.config.method import Method, incompatibility, load_method
from auvbench.config.scenario import load_scenario
from auvbench.config.schema import SuiteFile
from auvbench.config.study import Study, check_draws
from auvbench.core.errors import ConfigError
from auvbench.core.io import canonical_hash, read_yaml


@dataclass(frozen=True)
class Family:
    """One family of a suite: its study (scenario, methods, draws, runs, seed) and its group."""

    name: str
    group: str
    study: Study  # its methods: those of the suite that can run the family's scenario
    excluded: tuple[tuple[str, str], ...] = ()  # (method, why) of those that cannot


@dataclass(frozen=True)
class Suite:
    """A validated suite: its families (each a study over the same methods), baselines and seed."""

    name: str
    source: str
    description: str
    seed: int
    baselines: tuple[str, ...]
    methods: tuple[Method, ...]
    families: tuple[Family, ...]
    resolved: dict[str, Any]

    @property
    def hash(self) -> str:
        """sha256 of the resolved suite (families, draws, runs, seed, every method's resolved file)."""
        return canonical_hash(self.resolved)

    @property
    def draws_hash(self) -> str:
        """sha256 of what fixes the draws (every family's scenario, draws, runs and seed), not the methods: two
        scoreboards with the same draws_hash ran their methods on the same conditions."""
        keep = ("study", "scenario", "draws", "runs", "seed")
        return canonical_hash([{k: f.study.resolved[k] for k in keep} for f in self.families])


def family_seed(seed: int, name: str) -> int:
    """The seed a family draws from (see the module docstring)."""
    return int(hashlib.sha256(f"{seed}/{name}".encode()).hexdigest()[:8], 16)


def load_suite(
    ref: str, methods: list[Method] | None = None, runs: int | None = None, seed: int | None = None
) -> Suite:
    """Load and validate a suite file (bundled name in scenarios/suites/ or a path) for the given methods
    (added after the baselines; a method already among them is not run twice)."""
    from auvbench.core import limits

    path = locate(ref, "suites", "suite")
    source = path.name
    check_name(path.stem, source, path)
    spec: SuiteFile = validate(SuiteFile, read_yaml(path), source)
    seed = spec.seed if seed is None else seed
    try:
        baselines = [load_method(m) for m in spec.baselines]
    except ConfigError as exc:
        raise ConfigError(f"{source}: baselines: {exc}") from None
    chosen = list(baselines)
    for m in methods or []:
        if m.name not in {c.name for c in chosen}:
            chosen.append(m)
    if len({b.name for b in baselines}) != len(baselines):
        raise ConfigError(f"{source}: baselines: a method is listed twice")
    names: set[str] = set()
    families = []
    total = 0
    for i, fam in enumerate(spec.families):
        where = f"{source}: families[{i}]"
        check_name(fam.name, where)
        check_name(fam.group, f"{where} ({fam.name}): group")
        if fam.name in names:
            raise ConfigError(f"{where}: name: the family {fam.name!r} is listed twice")
        names.add(fam.name)
        try:
            scenario = load_scenario(fam.scenario)
        except ConfigError as exc:
            raise ConfigError(f"{where} ({fam.name}): scenario: {exc}") from None
        draws = fam.draws.model_dump(exclude_none=True)
        check_draws(draws, scenario, f"{where} ({fam.name})")
        n = fam.runs if runs is None else runs
        limits.check("RUNS", n, f"{where} ({fam.name}): runs (or --n)")
        excluded = tuple((m.name, why) for m in chosen if (why := incompatibility(scenario, m)))
        for b in baselines:
            if b.name in dict(excluded):
                raise ConfigError(f"{where} ({fam.name}): baseline {dict(excluded)[b.name]}")
        runnable = tuple(m for m in chosen if m.name not in dict(excluded))
        total += n * len(runnable)
        f_seed = family_seed(seed, fam.name)
        resolved = {
            "study": fam.name,
            "suite": path.stem,
            "group": fam.group,
            "description": fam.description,
            "scenario": scenario.resolved,
            "methods": [m.resolved for m in runnable],
            "reference": chosen[0].name,
            "runs": n,
            "seed": f_seed,
            "chunk_size": spec.chunk_size,
            "draws": draws,
            "sweep": {},
        }
        study = Study(
            name=fam.name,
            source=str(path),
            description=fam.description or scenario.description,
            scenario=scenario,
            methods=runnable,
            reference=chosen[0].name,
            runs=n,
            seed=f_seed,
            chunk_size=spec.chunk_size,
            draws=draws,
            sweep={},
            resolved=resolved,
        )
        families.append(Family(fam.name, fam.group, study, excluded))
    limits.check("SIMULATIONS", total, f"{source}: runs x methods over every family")
    resolved = {
        "suite": path.stem,
        "description": spec.description,
        "seed": seed,
        "baselines": [b.name for b in baselines],
        "families": [{**f.study.resolved, "methods": None} for f in families],
        "methods": [m.resolved for m in chosen],
    }
    return Suite(
        name=path.stem,
        source=str(path),
        description=spec.description,
        seed=seed,
        baselines=tuple(b.name for b in baselines),
        methods=tuple(chosen),
        families=tuple(families),
        resolved=resolved,
    )
