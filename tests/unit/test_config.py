"""Loading and validating YAML: every mistake is one line naming the file and the key."""

from pathlib import Path

import pytest
import yaml

from auvbench.config import ConfigError, bundled_names, json_schema, load_method, load_scenario

ROOT = Path(__file__).resolve().parents[2] / "scenarios"


def _write(tmp_path, name, data):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return str(path)


def _case2(**changes):
    data = yaml.safe_load((ROOT / "case2.yaml").read_text())
    data.update(changes)
    return data


def _error(fn, *args) -> str:
    with pytest.raises(ConfigError) as exc:
        fn(*args)
    msg = str(exc.value)
    assert "\n" not in msg
    return msg


def test_bundled_files_all_load():
    for name in bundled_names(""):
        load_scenario(name)
    for name in bundled_names("methods"):
        load_method(name)
    assert {"case1", "case2"} <= set(bundled_names(""))
    assert {"alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc", "open-loop"} <= set(bundled_names("methods"))


def test_case2_expresses_eq39_eq40_exactly():
    sc = load_scenario("case2")
    u = sc.schedules["current.u"]
    assert [p.start for p in u] == [0.0, 100.0, 200.0]
    assert [(t.kind, t.a, t.omega, t.phi) for p in u for t in p.terms] == [
        ("sin", 0.2, 0.3, 0.0),
        ("cos", 0.3, 0.5, 0.0),
        ("cos", 0.15, 0.1, 0.0),
    ]
    r = sc.schedules["disturbance.r"]
    assert [(t.kind, t.a, t.omega) for p in r for t in p.terms] == [
        ("sin", 0.25, 0.2),
        ("sin", 0.35, 0.3),
        ("cos", 0.5, 0.5),
    ]
    assert sc.n_steps == 30000 and sc.output_interval == 0.1


def test_method_defaults_are_spec6():
    m = load_method("ndo-absc")
    c = m.controller_params
    assert (c["k_b"], c["k_1"], c["k_theta"], c["k_psi"], c["k_u"], c["k_q"], c["k_r"]) == (1, 1, 2, 4, 1, 1, 2)
    assert (c["h_1"], c["h_2"], c["h_3"], c["k_delta_1"], c["epsilon"], c["T_f"], c["u_d"]) == (
        5,
        5,
        5,
        0.01,
        0.05,
        0.05,
        1.8,
    )
    assert c["observer"] is True and load_method("alos-bs").controller_params["observer"] is False
    assert load_method("ilos-ndobs").guidance_params == {"lookahead": 2.5, "sigma_y": 0.3, "sigma_z": 0.3}


def test_wrong_type_names_file_and_key(tmp_path):
    data = _case2()
    data["current"]["u"][1]["terms"][0]["omega"] = "fast"
    msg = _error(load_scenario, _write(tmp_path, "case2.yaml", data))
    assert msg == "case2.yaml: current.u[1].terms[0].omega: expected a number, got 'fast'"


def test_unknown_key_with_hint(tmp_path):
    msg = _error(load_scenario, _write(tmp_path, "s.yaml", _case2(duraton=3.0)))
    assert msg == "s.yaml: duraton: unknown key (did you mean 'duration'?)"
    data = _case2()
    data["initial"]["psii"] = 0.1
    assert "s.yaml: initial.psii: unknown key (did you mean 'psi'?)" == _error(
        load_scenario, _write(tmp_path, "s.yaml", data)
    )


def test_negative_step(tmp_path):
    msg = _error(load_scenario, _write(tmp_path, "s.yaml", _case2(dt=-0.01)))
    assert msg == "s.yaml: dt: expected a number > 0.0, got -0.01"


def test_dt_that_does_not_divide_a_switch_time(tmp_path):
    msg = _error(load_scenario, _write(tmp_path, "s.yaml", _case2(dt=0.03)))
    assert msg.startswith("s.yaml: dt: expected a step that divides")
    msg = _error(load_scenario, _write(tmp_path, "s.yaml", _case2(dt=0.07, duration=7.0)))
    assert "current.u[1].start = 100.0 is not a multiple of 0.07" in msg


def test_missing_key_bool_as_number_and_bad_yaml(tmp_path):
    data = _case2()
    del data["initial"]["x"]
    assert _error(load_scenario, _write(tmp_path, "s.yaml", data)) == "s.yaml: initial.x: missing required key"
    assert _error(load_scenario, _write(tmp_path, "s.yaml", _case2(duration=True))).endswith(
        "duration: expected a number, got true"
    )
    assert "s.yaml: not valid YAML (line 2, column 1)" in _error(
        load_scenario, _write(tmp_path, "s.yaml", "a: [1, 2\n")
    )
    assert "expected a mapping" in _error(load_scenario, _write(tmp_path, "s.yaml", "- 1\n"))


def test_exponent_without_a_dot_is_a_number(tmp_path):
    text = (ROOT / "case1.yaml").read_text().replace("dt: 0.01 ", "dt: 1e-2 ")
    assert load_scenario(_write(tmp_path, "s.yaml", text)).dt == 0.01


def test_unknown_names_with_hints(tmp_path):
    assert _error(load_method, "ndo-absk").startswith("unknown method 'ndo-absk' (did you mean 'ndo-absc'?)")
    assert _error(load_scenario, "case3").startswith("unknown scenario 'case3' (did you mean 'case2'?)")
    assert _error(load_scenario, "nowhere/case.yaml") == "nowhere/case.yaml: no such scenario file"
    data = _case2()
    data["path"]["type"] = "spiral"
    assert "s.yaml: path.type: expected one of s-curve, line" in _error(load_scenario, _write(tmp_path, "s.yaml", data))
    data["path"] = {"type": "s-curve", "amplitud": 3.0, "s_range": [0.0, 100.0]}
    assert _error(load_scenario, _write(tmp_path, "s.yaml", data)).startswith(
        "s.yaml: path.amplitud: unknown key for a 's-curve' path (did you mean 'amplitude'?)"
    )
    data["vehicle"] = "table2"
    assert "unknown vehicle 'table2'" in _error(load_scenario, _write(tmp_path, "s.yaml", data))


def test_schedule_shape_errors(tmp_path):
    data = _case2()
    data["current"]["u"][0]["start"] = 5.0
    assert "current.u[0].start: the first piece must start at 0" in _error(
        load_scenario, _write(tmp_path, "s.yaml", data)
    )
    data = _case2()
    data["current"]["u"][2]["start"] = 50.0
    assert "current.u[2].start: pieces must start in increasing order" in _error(
        load_scenario, _write(tmp_path, "s.yaml", data)
    )
    data = _case2()
    data["current"]["u"][0]["terms"][0]["kind"] = "tan"
    assert "current.u[0].terms[0].kind: expected 'const', 'sin', 'cos' or 'gauss-markov', got 'tan'" in _error(
        load_scenario, _write(tmp_path, "s.yaml", data)
    )
    data = _case2()
    del data["current"]["u"][0]["terms"][0]["omega"]
    assert "current.u[0].terms[0].omega: missing required key" in _error(
        load_scenario, _write(tmp_path, "s.yaml", data)
    )


def test_method_errors(tmp_path):
    base = yaml.safe_load((ROOT / "methods" / "los-ndobs.yaml").read_text())
    bad = {**base, "guidance": {"type": "los", "k_alpha": 1.0}}
    assert _error(load_method, _write(tmp_path, "m.yaml", bad)) == (
        "m.yaml: guidance.k_alpha: not a parameter of 'los' (it takes: lookahead)"
    )
    bad = {**base, "guidance": {"type": "pursuit"}}
    assert "m.yaml: guidance.type: expected one of none, los, ilos, alos, alos3d, got 'pursuit'" == _error(
        load_method, _write(tmp_path, "m.yaml", bad)
    )
    bad = {**base, "variants": {"frame": "paper"}}
    assert "m.yaml: variants.frame: expected 'standard' or 'paper-eq8', got 'paper'" == _error(
        load_method, _write(tmp_path, "m.yaml", bad)
    )
    bad = {**base, "controller": {"type": "backstepping", "k_u": "high"}}
    assert "m.yaml: controller.k_u: expected a number, got 'high'" == _error(
        load_method, _write(tmp_path, "m.yaml", bad)
    )
    bad = {**base, "thrust_limits": {"X": -5.0}}
    assert "m.yaml: thrust_limits.X: expected a number > 0.0" in _error(load_method, _write(tmp_path, "m.yaml", bad))


def test_overrides_are_validated_like_the_file():
    assert load_method("ndo-absc", {"guidance.k_alpha": 2.0}).guidance_params["k_alpha"] == 2.0
    msg = _error(load_method, "ndo-absc", {"controller.k_uu": 2.0})
    assert msg == "ndo-absc.yaml (with --set): controller.k_uu: unknown key (did you mean 'k_u'?)"


def test_plant_perturbation_leaves_the_controller_model_alone(tmp_path):
    data = _case2(plant={"scale": {"m": 1.2}, "set": {"X_u": -10.0}})
    sc = load_scenario(_write(tmp_path, "s.yaml", data))
    assert sc.plant.m == pytest.approx(1.2 * 33.68) and sc.plant.X_u == -10.0
    assert sc.vehicle.m == 33.68 and sc.plant.m1 == pytest.approx(1.2 * 33.68 + 0.93)
    data = _case2(plant={"scale": {"mass": 1.2}})
    assert "s.yaml: plant.scale.mass: not a Table 1 parameter" in _error(
        load_scenario, _write(tmp_path, "s.yaml", data)
    )


def test_json_schema_exports():
    schemas = json_schema()
    assert set(schemas) == {"scenario", "method", "vehicle", "study", "suite"}
    assert "duration" in schemas["scenario"]["properties"]
    assert "families" in schemas["suite"]["properties"] and "draws" in schemas["study"]["properties"]


def test_gauss_markov_terms_are_validated(tmp_path):
    def with_term(term):
        data = _case2()
        data["current"]["u"] = [{"start": 0.0, "terms": [term]}]
        return _write(tmp_path, "s.yaml", data)

    ok = load_scenario(with_term({"kind": "gauss-markov", "a": 0.1, "tau": 20.0, "bound": 0.3, "seed": 4}))
    term = ok.schedules["current.u"][0].terms[0]
    assert (term.tau, term.bound, term.seed, term.step) == (20.0, 0.3, 4, 0.1)
    assert "terms[0].tau: missing required key" in _error(load_scenario, with_term({"kind": "gauss-markov", "a": 0.1}))
    assert "terms[0].tau: only a 'gauss-markov' term takes it" in _error(
        load_scenario, with_term({"kind": "sin", "a": 0.1, "omega": 0.2, "tau": 3.0})
    )
    assert "a 'gauss-markov' term takes a, tau, bound, seed, step" in _error(
        load_scenario, with_term({"kind": "gauss-markov", "a": 0.1, "tau": 3.0, "omega": 1.0})
    )
    assert "terms[0].tau: expected a number > 0.0" in _error(
        load_scenario, with_term({"kind": "gauss-markov", "a": 0.1, "tau": -3.0})
    )
