"""Kinematic (eq. 15) and dynamic (eqs 20-35) backstepping control, the NDO, and the command filters."""

BACKSTEPPING = 0
OPEN_LOOP = 1

SGN_TANH = 0
SGN_SIGN = 1
#: Variant `sgn` of SPEC §5: names used in method files -> engine codes.
SGN_VARIANTS = {"tanh": SGN_TANH, "sign": SGN_SIGN}
