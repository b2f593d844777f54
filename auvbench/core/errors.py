"""One hierarchy of user-facing errors: the CLI catches :class:`AuvbenchError` in one place.

Every message is one line that names the file (or option) and the key, and says what was expected. The exit
code is 2 for a user's mistake (bad input, missing results) and 1 for a fault met while working (a full disk).
"""

from __future__ import annotations


class AuvbenchError(Exception):
    """A problem the user can fix, reported as one line and an exit code (no traceback)."""

    exit_code = 2


class ConfigError(AuvbenchError):
    """A mistake in a scenario, method, vehicle or study file (or in a `--set` override)."""


class ResultsError(AuvbenchError):
    """Stored results are missing, unreadable or inconsistent."""


class PluginError(AuvbenchError):
    """A user law that cannot be imported or does not follow the contract."""


class UsageError(AuvbenchError):
    """A mistake on the command line itself (an option's value, a selection that names nothing)."""
