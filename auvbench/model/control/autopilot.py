"""Autopilots that command the fins directly, as Fossen's MSS toolbox flies REMUS 100 (CRAFT/AUV/SIMremus100.m):
an integral sliding-mode heading autopilot on the rudder (GNC/integralSMCheading.m) and a PID pitch autopilot
on the stern planes; the propeller at a held rpm.

Heading (integral SMC on Nomoto's first-order model T r' + r = K delta_r), e = ssa(psi - psi_d):

    r_r' = a_d - 2 lambda (r - r_d) - lambda^2 e,   r_r = r_d - 2 lambda e - lambda^2 int e,   sigma = r - r_r
    delta_r = (T r_r' + r_r - K_d sigma - K_sigma sat(sigma / phi_b)) / K

with sat(x) = x for |x| <= 1, else sign(x) (the boundary layer). MSS's SMC mode: K_d = 0, K_sigma = 0.05; its
PID mode K_d = 0.5, K_sigma = 0. In ALOS mode lambda = 1 and a_d = 0 (no reference acceleration).

Pitch (MSS's head revision, 2025: the gains from the pitch inertia M_55 = I_y + added mass and omega = 0.8):

    delta_s = -(-K_p ssa(theta - theta_d) - K_d q - K_i int ssa(theta - theta_d))

MSS computes the bracket and sends its negative to the stern planes (ui = [delta_r, -delta_s, n]): a negative
stern-plane angle pitches the nose up, in MSS's REMUS model and in this one (auvbench.model.plants.remus100).
"""

from __future__ import annotations

from auvbench.core.angles import wrap
from auvbench.core.jit import kernel


@kernel
def boundary_sat(x: float) -> float:
    """sat(x): x inside [-1, 1], else its sign (the boundary layer of the sliding mode)."""
    if x > 1.0:
        return 1.0
    if x < -1.0:
        return -1.0
    return x


@kernel
def ismc_heading(psi, r, psi_d, r_d, a_d, psi_int, K_d, K_sigma, lam, phi_b, K, T):
    """Rudder angle of MSS's integral sliding-mode heading autopilot (module docstring); ``psi_int`` is the
    integral of ssa(psi - psi_d), whose rate is that error (returned second)."""
    e = wrap(psi - psi_d)
    r_r_dot = a_d - 2.0 * lam * (r - r_d) - lam * lam * e
    r_r = r_d - 2.0 * lam * e - lam * lam * psi_int
    sigma = r - r_r
    return (T * r_r_dot + r_r - K_d * sigma - K_sigma * boundary_sat(sigma / phi_b)) / K, e


@kernel
def pid_pitch(theta, q, theta_d, theta_int, K_p, K_d, K_i):
    """Stern-plane angle of MSS's PID pitch autopilot (module docstring, its sign included); ``theta_int`` is
    the integral of ssa(theta - theta_d), whose rate is that error (returned second)."""
    e = wrap(theta - theta_d)
    return K_p * e + K_d * q + K_i * theta_int, e
