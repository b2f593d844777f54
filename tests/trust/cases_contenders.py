"""Bad inputs of the contenders' method files (issue 28), registered in tests.trust.cases.CASES (the same
promise: exit 2, one line naming the file and the key, no traceback, nothing written)."""

from __future__ import annotations

from pathlib import Path

from tests.trust.cases import _yaml, case, method

RUN = ["run", "case2"]


def _alos3d(sb: Path, **guidance) -> list[str]:
    data = method("alos3d-bs")
    data["guidance"] = {**data["guidance"], **guidance}
    return [*RUN, "-m", _yaml(sb / "m.yaml", data), "--out", str(sb / "out")]


@case("contenders", "alos3d-projection-misspelt")
def _projection_word(sb):
    return _alos3d(sb, projection="smoth"), 2, r"m.yaml: guidance.projection: expected 'smooth' or 'freeze'"


@case("contenders", "alos3d-negative-lookahead")
def _negative_lookahead(sb):
    return _alos3d(sb, delta_v=-4.0), 2, r"m.yaml: guidance.delta_v: expected a number > 0"


@case("contenders", "alos3d-zero-bound")
def _zero_bound(sb):
    return _alos3d(sb, bound_deg=0.0), 2, r"m.yaml: guidance.bound_deg: expected a number > 0"


@case("contenders", "alos3d-unknown-key")
def _unknown_key(sb):
    return _alos3d(sb, gama_h=1.0), 2, r"m.yaml: guidance.gama_h: unknown key \(did you mean 'gamma_h'\?\)"


@case("contenders", "alos3d-gain-as-text")
def _text_gain(sb):
    return _alos3d(sb, gamma_h="0.5"), 2, r"m.yaml: guidance.gamma_h: expected a number"
