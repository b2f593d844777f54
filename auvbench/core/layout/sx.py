"""The signal vector's indices by name: ``sig[sx.y_e]`` is the cross-track error, ``sig[sx.N_cmd]`` the yaw
moment command (and ``sig[sx.n_cmd]`` the propeller's).

Each name is a signal of :data:`auvbench.core.layout.SIGNAL_TABLE` (the column names of trajectory.csv), its
value the signal's position; made from the table, so a name and its index cannot disagree. The compiled code
reads them as constants.
"""

from __future__ import annotations

from auvbench.core.layout import SIGNALS

globals().update({name: i for i, name in enumerate(SIGNALS)})
