"""Plants: the vehicle models the engine can simulate, one registry.

- ``table1`` (the default): the paper's 5-DOF model with roll neglected, eqs (3)-(4) (:mod:`auvbench.model.vehicle`);
- ``remus100``: Fossen's REMUS 100, 6-DOF with roll, its own propeller and fins (:mod:`.remus100`).

A vehicle file names its model (``model:``; absent means table1). A new plant is one file with its equations
and one entry here (its code in PLANTS, its branch in the engine's ``plant_rates``).
"""

from __future__ import annotations

from auvbench.model.plants.remus100 import Remus
from auvbench.model.registry import PLANTS, REMUS100, TABLE1

__all__ = ["PLANTS", "REMUS100", "TABLE1"]


#: Gravity (m/s^2), as in Fossen's REMUS 100 model.
GRAVITY = 9.81

#: The placeholder of a run whose plant is not REMUS (the engine's Problem always carries the record).
NO_REMUS = Remus(**dict.fromkeys(Remus._fields, 1.0))._replace(strips=1, roll_torque=0.0)
