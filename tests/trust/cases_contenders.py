"""Bad inputs of the contenders' method files (issue 28), registered in tests.trust.cases.CASES (the same
promise: exit 2, one line naming the file and the key, no traceback, nothing written)."""

from __future__ import annotations

from pathlib import Path

from tests.trust.cases import _yaml, case, method, scenario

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


@case("contenders", "autopilot-on-ideal-actuators")
def _autopilot_ideal(sb):
    return [*RUN, "-m", "alos3d-smc", "--out", str(sb / "out")], 2, r"'autopilot' commands the rudder"


def _smc(sb: Path, **section) -> list[str]:
    data = method("alos3d-smc")
    data.update(section)
    return ["run", "remus-case2", "-m", _yaml(sb / "m.yaml", data), "--out", str(sb / "out")]


@case("contenders", "los-observer-rate-misspelt")
def _observer_rate(sb):
    return _smc(sb, los_observer={"K_f": 0.5, "rate": "msss"}), 2, r"m.yaml: los_observer.rate: expected"


@case("contenders", "los-observer-zero-gain")
def _observer_gain(sb):
    return _smc(sb, los_observer={"K_f": 0.0}), 2, r"m.yaml: los_observer.K_f: expected a number > 0"


@case("contenders", "los-observer-unknown-key")
def _observer_key(sb):
    return _smc(sb, los_observer={"Kf": 0.5}), 2, r"m.yaml: los_observer.Kf: unknown key"


@case("contenders", "autopilot-unknown-gain")
def _autopilot_key(sb):
    return _smc(sb, controller={"type": "autopilot", "k_theta": 2.0}), 2, r"m.yaml: controller.k_theta: not a parameter"


@case("contenders", "autopilot-negative-nomoto")
def _autopilot_nomoto(sb):
    return _smc(sb, controller={"type": "autopilot", "nomoto_K": -0.25}), 2, r"m.yaml: controller.nomoto_K: expected"


SQUARE = [[0.0, 0.0, 0.0], [100.0, 0.0, 0.0], [100.0, 100.0, 0.0]]


def _segments(sb: Path, sampled=True, **path) -> list[str]:
    data = scenario(path={"type": "segments", "points": SQUARE, "s_range": [0.0, 200.0], **path})
    if sampled:
        data["control"] = {"rate_hz": 10}
    return ["run", _yaml(sb / "s.yaml", data), "-m", "ndo-absc", "--out", str(sb / "out")]


@case("contenders", "switch-radius-holds-two-waypoints")
def _radius_too_big(sb):
    return _segments(sb, switch_radius=150.0), 2, r"s.yaml: path.switch_radius: expected a number >= 0 below"


@case("contenders", "switch-radius-negative")
def _radius_negative(sb):
    return _segments(sb, switch_radius=-5.0), 2, r"s.yaml: path.switch_radius: expected a number >= 0"


@case("contenders", "switch-radius-as-text")
def _radius_text(sb):
    return _segments(sb, switch_radius="5"), 2, r"s.yaml: path.switch_radius: expected a number"


@case("contenders", "switch-radius-without-sampled-control")
def _radius_continuous(sb):
    return _segments(sb, sampled=False, switch_radius=5.0), 2, r"s.yaml: path.switch_radius: the switch happens at a"


@case("contenders", "switch-radius-on-a-spline")
def _radius_spline(sb):
    data = scenario(path={"type": "waypoints", "points": SQUARE, "s_range": [0.0, 200.0], "switch_radius": 5.0})
    args = ["run", _yaml(sb / "s.yaml", data), "-m", "ndo-absc", "--out", str(sb / "out")]
    return args, 2, r"s.yaml: path.switch_radius: unknown key for a 'waypoints' path"
