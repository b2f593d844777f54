"""Configuration: the only package that reads scenario, method, vehicle, study and suite files.

Each file kind is parsed in one module (:mod:`~auvbench.config.scenario`, :mod:`~auvbench.config.method`,
:mod:`~auvbench.config.study`, :mod:`~auvbench.config.suite`) against its schema
(:mod:`~auvbench.config.schema`); files are found by :mod:`~auvbench.config.files` and every mistake is one
line (:mod:`~auvbench.config.messages`).
"""

from auvbench.config.files import bundled_names, describe
from auvbench.config.method import Method, load_method, write_method_file
from auvbench.config.scenario import Scenario, load_scenario, load_vehicle
from auvbench.config.schema import json_schema
from auvbench.config.study import PLANT_DRAW_KEYS, SWEEP_PARAMS, Study, load_study, parse_sweep
from auvbench.config.suite import Family, Suite, load_suite
from auvbench.core.errors import ConfigError
from auvbench.core.io import canonical_hash as config_hash
from auvbench.core.io import parse_yaml_value as parse_value

__all__ = [
    "PLANT_DRAW_KEYS",
    "SWEEP_PARAMS",
    "ConfigError",
    "Family",
    "Method",
    "Scenario",
    "Study",
    "Suite",
    "bundled_names",
    "config_hash",
    "describe",
    "json_schema",
    "load_method",
    "load_scenario",
    "load_study",
    "load_suite",
    "load_vehicle",
    "parse_sweep",
    "parse_value",
    "write_method_file",
]
