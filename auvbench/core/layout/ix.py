"""The state vector's indices by name: ``X[ix.theta]`` is the pitch, ``X[ix.xi_q]`` the command filter of q_d.

Each name is a state of :data:`auvbench.core.layout.STATE_TABLE` (the column names of trajectory.csv), its
value the state's position; made from the table, so a name and its index cannot disagree. The compiled code
reads them as constants.
"""

from __future__ import annotations

from auvbench.core.layout import STATES

globals().update({name: i for i, name in enumerate(STATES)})
