"""User-defined control laws: `controller: {type: python, entry: "package.module:factory"}` in a method file,
or a method file registered by an installed package under the entry-point group ``auvbench.methods``.

The contract (see docs/tutorial.md, and tests/fixtures/auvbench_pid for a worked example):

``factory(params: dict, vehicle: auvbench.model.vehicle.Vehicle) -> law``, where ``params`` is the method file's
``controller.params`` mapping and ``vehicle`` the controller's nominal model (Table 1 and m1..m5). The law:

- ``law.state_names``: a tuple of names of the law's own states (integrators, filters); may be empty;
- ``law.initial_state(signals) -> sequence``: their values at t = 0 (optional when there are none);
- ``law(t, x, signals, z) -> (X, M, N, dz)``: the inputs X_tau [N], M_tau, N_tau [N m] and the derivative of
  its states, from the time t [s], the plant state x (a float array: x, y, z, theta, psi, u_r, v_r, w_r, q, r),
  the signals of the benchmark at this stage (a dict: errors x_e, y_e, z_e, desired angles theta_d, psi_d and
  their filtered rates, path angles, ... — auvbench.core.layout.SIGNALS) and its states z. It must not keep hidden state
  between calls (the RK4 stages call it at trial states); everything it integrates goes in z.

The benchmark keeps what makes results comparable: the method file's guidance law gives theta_d and psi_d,
the virtual target moves by eq. (15), thrust limits apply, and the same metrics, failure checks and files are
written. Such a law runs interpreted (a Python RK4 loop around the compiled equations).

The compiled contract: the factory returns a :class:`CompiledLaw` whose ``fn`` is a numba ``njit`` function;
then the whole loop is compiled with the law inlined (specialised per law, compiled on first use in a process).
"""

from __future__ import annotations

import importlib
import sys
from dataclasses import dataclass
from typing import Any

import numpy as np

from auvbench.core.errors import PluginError

__all__ = ["CompiledLaw", "PluginError", "check_methods", "entry_point_methods", "load_law", "resolve_entry"]


@dataclass(frozen=True)
class CompiledLaw:
    """What a factory returns to run compiled: a numba-jitted ``fn(t, x, sig, z, p, out)`` that writes
    X, M, N into out[0:3] and dz into out[3:]; x is the augmented state (auvbench.core.layout.STATES), sig the
    signal array (indexed by name with auvbench.core.layout.sx: sig[sx.y_e], sig[sx.psi_d], ...; the flat
    S_YE, S_PSD, ... still work), z the law's states, p its parameters."""

    fn: Any
    params: Any  # sequence of floats, passed as a float64 array p
    state_names: tuple[str, ...] = ()
    initial_state: Any = ()  # sequence of floats


def resolve_entry(entry: str, folder: str | None = None):
    """The factory named by 'package.module:factory', its module looked for first in ``folder`` (the method
    file's, so that a law next to its method file needs no installing), then in the installed packages."""
    module_name, _, attr = entry.partition(":")
    added = folder is not None and folder not in sys.path
    if added:
        sys.path.insert(0, folder)
    try:
        module = importlib.import_module(module_name)
    except (Exception, SystemExit) as exc:  # noqa: BLE001 - a user's import error (or exit), in one line
        raise PluginError(f"cannot import {module_name!r}: {type(exc).__name__}: {exc}") from None
    finally:
        if added:
            sys.path.remove(folder)
    factory = getattr(module, attr, None)
    if not callable(factory):
        raise PluginError(f"{module_name!r} has no callable {attr!r}")
    return factory


def load_law(entry: str, params: dict[str, Any], vehicle, folder: str | None = None):
    """Build a law from its factory and check the contract; with vehicle None only the import is checked."""
    factory = resolve_entry(entry, folder)
    if vehicle is None:
        return None
    try:
        law = factory(dict(params), vehicle)
    except (Exception, SystemExit) as exc:  # noqa: BLE001
        raise PluginError(f"{entry}: the factory failed: {type(exc).__name__}: {exc}") from None
    if isinstance(law, CompiledLaw):
        return _checked_compiled(entry, law)
    if not callable(law):
        raise PluginError(f"{entry}: the factory must return a callable law(t, x, signals, z) or a CompiledLaw")
    names = tuple(getattr(law, "state_names", ()))
    if not all(isinstance(n, str) for n in names):
        raise PluginError(f"{entry}: law.state_names must be a tuple of strings")
    return law


def _checked_compiled(entry: str, law: CompiledLaw) -> CompiledLaw:
    """A CompiledLaw whose function is compiled and whose numbers are finite floats, else one line."""
    if not hasattr(law.fn, "py_func") or not hasattr(law.fn, "signatures"):
        raise PluginError(
            f"{entry}: CompiledLaw.fn must be a numba.njit function (got {type(law.fn).__name__}); a plain Python "
            "law is returned as a callable law(t, x, signals, z) instead"
        )
    if len(tuple(law.initial_state)) != len(law.state_names):
        raise PluginError(f"{entry}: CompiledLaw.initial_state must have one value per state name")
    for what in ("params", "initial_state"):
        try:
            values = np.asarray(getattr(law, what), dtype=float).reshape(-1)
        except (TypeError, ValueError, OverflowError):
            raise PluginError(f"{entry}: CompiledLaw.{what} must be a sequence of numbers") from None
        if not np.all(np.isfinite(values)):
            raise PluginError(f"{entry}: CompiledLaw.{what} must be finite, got {values.tolist()[:6]}")
    return law


def entry_point_methods() -> dict[str, Any]:
    """Method files registered by installed packages: {name: entry point} of the group 'auvbench.methods'.

    An entry point loads to a callable that returns the path of its method file.
    """
    from importlib.metadata import entry_points

    return {ep.name: ep for ep in entry_points(group="auvbench.methods")}


def check_methods(methods, vehicle) -> None:
    """Build every python law once with the scenario's vehicle, so a failing factory stops before any run."""
    for m in methods:
        if m.controller == "python":
            c = m.controller_params
            try:
                load_law(c["entry"], c["params"], vehicle, m.law_folder)
            except PluginError as exc:
                raise PluginError(f"{m.name}: {exc}") from None
