"""Bundled scenario, method and vehicle files (data only; read through auvbench.config)."""
