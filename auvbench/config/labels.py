"""One label per method: what tables, legends and sentences call it, from its file's ``label:``.

A method's label is its file's ``label:`` (else its name). The bundled method files are read here once; the
method files a results folder holds (the tuned, calibrated and learned ones) and the methods a command runs
are added with :func:`register` / :func:`register_folder`, so that a report names a method as its file does
wherever it appears. The paper's numerals (I-IV) are the short form of the paper's four only.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from auvbench.config.files import bundled_names, locate
from auvbench.core.errors import ConfigError
from auvbench.core.io import read_yaml
from auvbench.model.paper import PAPER_NUMERALS

_registered: dict[str, str] = {}


def _label_of(data, fallback: str) -> tuple[str, str]:
    """(name, label) of a method file's raw mapping, read without full validation."""
    name = data.get("name") or fallback
    label = data.get("label")
    return str(name), str(label) if isinstance(label, str) and label.strip() else str(name)


@cache
def bundled() -> dict[str, str]:
    """{name: label} of the bundled method files."""
    return dict(_label_of(read_yaml(locate(n, "methods", "method")), n) for n in bundled_names("methods"))


def register(labels: dict[str, str]) -> None:
    """Add {name: label} pairs (the methods a command ran, the method files of a results folder)."""
    _registered.update(labels)


def register_folder(root: Path) -> None:
    """Add the labels of what a results folder holds: its runs' (manifest.json's ``label``) and those of its
    method files (written by tune, calibrate and train)."""
    from auvbench.core.errors import ResultsError
    from auvbench.core.jsonfile import read_json

    found = {}
    for path in sorted(Path(root).glob("*/*/manifest.json")):
        try:
            record = read_json(path)
        except ResultsError:  # a damaged manifest is reported by whatever reads the run
            continue
        if isinstance(record, dict) and isinstance(record.get("label"), str) and isinstance(record.get("method"), str):
            found[record["method"]] = record["label"]
    for path in sorted(Path(root).rglob("*.yaml")):
        try:
            data = read_yaml(path)
        except ConfigError:  # a file that cannot be read has no label to give
            continue
        if isinstance(data, dict) and {"guidance", "controller"} <= set(data):
            found.update([_label_of(data, path.stem)])
    register(found)


def method_label(name: str) -> str:
    """'I ALOS+BS' for alos-bs: a registered or bundled method's label, the name itself for any other."""
    return _registered.get(name) or bundled().get(name) or name


def short_label(name: str) -> str:
    """'IV' for a paper method (its numeral), the label for any other."""
    return PAPER_NUMERALS.get(name) or method_label(name)


__all__ = ["bundled", "method_label", "register", "register_folder", "short_label"]
