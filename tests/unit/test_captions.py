"""A caption states the numbers its figure draws: the spread over the methods, hand-checked."""

import math

import numpy as np

from auvbench.report.captions import _rms, _spread
from auvbench.report.figures.style import wrapped_deg


def test_the_spread_names_the_smallest_and_the_largest_by_their_labels():
    assert _spread({"alos-bs": 0.391, "ndo-absc": 0.142, "los-ndobs": 0.2}, ".2f", " m") == (
        "from 0.14 m (IV) to 0.39 m (I)"
    )
    assert _spread({"ndo-absc": 0.00848, "los-ndobs": 0.008481}, ".3g", "") == "0.00848 (II, IV alike)"
    assert _spread({"ilos-smc": 2.0}, ".1f", " m") == "2.0 m (ILOS+SMC (MSS))"
    assert _spread({}, ".1f", " m") == "no method finished"


def test_angle_differences_are_wrapped_before_their_rms():
    assert math.isclose(wrapped_deg(np.array([2 * math.pi + 0.1]))[0], math.degrees(0.1))
    assert math.isclose(wrapped_deg(np.array([-math.pi + 0.1 - 2 * math.pi]))[0], math.degrees(-math.pi + 0.1))
    assert math.isclose(_rms(np.array([3.0, -4.0])), math.sqrt(12.5))
    assert math.isnan(_rms(np.array([])))


def test_the_suite_captions_name_the_leaders_and_their_ties():
    from auvbench.report.captions import ecdf_message, poi_message, profile_message

    board = {
        "methods": ["alos-bs", "ndo-absc", "mine"],
        "profiles": {"taus": [1.0, 2.0], "curves": {"alos-bs": [0.1, 0.5], "ndo-absc": [0.6, 0.9], "mine": [0.3, 1]}},
        "poi": [
            {"method": "alos-bs", "over": [[0.5, 0.5, 0.5], [0.2, 0.1, 0.3], [0.4, 0.3, 0.5]]},
            {"method": "ndo-absc", "over": [[0.8, 0.7, 0.9], [0.5, 0.5, 0.5], [0.6, 0.5, 0.7]]},
            {"method": "mine", "over": [[0.6, 0.5, 0.7], [0.4, 0.3, 0.5], [0.5, 0.5, 0.5]]},
        ],
        "families": [
            {"name": "f", "ecdf": {"alos-bs": [0.0, 0.5], "ndo-absc": [0.0, 0.9], "mine": [0.1, 0.9]}},
            {"name": "g", "ecdf": {"alos-bs": [0.0, 1.0], "ndo-absc": [0.0, 1.0], "mine": [0.0, 1.0]}},
        ],
    }
    assert profile_message(board) == "the smallest path error of a draw (tau = 1): IV 60%, mine 30%, I 10%"
    assert poi_message(board) == "each method's surest win: I over mine 0.40; IV over I 0.80; mine over I 0.60"
    assert ecdf_message(board) == "the most (run, target) pairs reached by the end: f IV, mine 90%; g 3 methods 100%"
