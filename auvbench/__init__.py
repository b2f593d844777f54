"""auvbench: a benchmark of 3D path-following methods for underactuated AUVs."""

__version__ = "0.1.0"
