"""One label per method, from its file's `label:`: bundled, written by tune/train, recorded by a run."""

import json
from pathlib import Path

import pytest
import yaml

from auvbench.config import ConfigError, labels, load_method, write_method_file
from auvbench.config.schema import LABEL_CHARS
from auvbench.model.paper import PAPER_METHODS, PAPER_NUMERALS

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _fresh_registry(monkeypatch):
    monkeypatch.setattr(labels, "_registered", {})


def test_every_bundled_method_has_its_own_label():
    got = labels.bundled()
    assert set(got) == {p.stem for p in (ROOT / "scenarios" / "methods").glob("*.yaml")}
    assert all(label != name for name, label in got.items())  # each file gives one
    assert len(set(got.values())) == len(got)  # no two methods share a label
    for m in PAPER_METHODS:  # the paper's four are named by their numerals first
        assert got[m].startswith(PAPER_NUMERALS[m] + " ")
        assert labels.short_label(m) == PAPER_NUMERALS[m]
    assert labels.method_label("ndo-absc-projected") == "IV projected" == labels.short_label("ndo-absc-projected")


def test_a_method_without_a_label_is_called_by_its_name(tmp_path):
    doc = yaml.safe_load((ROOT / "scenarios" / "methods" / "los-ndobs.yaml").read_text())
    doc.pop("label")
    (tmp_path / "mine.yaml").write_text(yaml.safe_dump(doc))
    assert load_method(tmp_path / "mine.yaml").label == "mine"
    assert labels.method_label("mine") == "mine" and labels.method_label("never-seen") == "never-seen"
    doc["label"] = "My law"
    (tmp_path / "mine.yaml").write_text(yaml.safe_dump(doc))
    assert load_method(tmp_path / "mine.yaml").label == "My law"
    assert labels.method_label("mine") == "My law"  # registered when loaded: its figures show it


@pytest.mark.parametrize("bad", ["", "   ", "two\nlines", "x" * (LABEL_CHARS + 1), 3])
def test_a_bad_label_is_one_line_naming_the_key(tmp_path, bad):
    doc = yaml.safe_load((ROOT / "scenarios" / "methods" / "los-ndobs.yaml").read_text())
    doc["label"] = bad
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError) as err:
        load_method(tmp_path / "m.yaml")
    assert "label" in str(err.value) and "\n" not in str(err.value)


def test_a_written_method_file_keeps_its_label_and_a_results_folder_gives_it(tmp_path):
    method = load_method("ilos-ndobs")
    path = write_method_file(method, tmp_path / "tuned" / "x.yaml", "ilos-ndobs-tuned", {}, "d", "III, tuned")
    assert load_method(path).label == "III, tuned"
    long = write_method_file(method, tmp_path / "y.yaml", "y", {}, "d", "z" * 60)
    assert len(load_method(long).label) == LABEL_CHARS  # shortened, still loadable
    run = tmp_path / "case2" / "mine"
    run.mkdir(parents=True)
    (run / "manifest.json").write_text(json.dumps({"method": "mine", "label": "My law"}))
    (tmp_path / "notes.yaml").write_text("just: a note\n")  # not a method file: ignored
    labels._registered.clear()
    labels.register_folder(tmp_path)
    assert labels.method_label("ilos-ndobs-tuned") == "III, tuned" and labels.method_label("mine") == "My law"


def test_the_committed_method_files_of_the_results_have_labels():
    files = [p for p in (ROOT / "results").rglob("*.yaml")]
    assert files
    for p in files:
        method = load_method(p)
        assert method.label != method.name, p
