"""The field table is the one source: schema, reference page and both engines agree with it."""
from __future__ import annotations

import dataclasses

import pytest

from chute_core.errors import SceneError
from chute_core.fields import (FIELDS, check_section, did_you_mean, number_text_hint, reference_markdown, schema_text,
                               section_fields, suggestion)
from chute_core.yamlfile import load_yaml
from continuum.parameters import KNOWN_NAMES, Parameters
from continuum.solver import NUMERIC_KEYS
from lammps_inputs.settings import DemSettings
from tests.helpers import REPO


def test_committed_schema_and_reference_page_are_written_from_the_table():
    stale = "stale: run `python -m chute_core` and commit"
    assert (REPO / "workflow/schemas/scene.schema.yaml").read_text() == schema_text(), stale
    assert (REPO / "docs/scene_reference.md").read_text() == reference_markdown(), stale


def test_every_engine_setting_is_a_field_and_every_field_an_engine_setting():
    assert set(section_fields("params")) == set(KNOWN_NAMES)
    assert set(section_fields("continuum")) == set(NUMERIC_KEYS)
    assert set(section_fields("dem")) == {f.name for f in dataclasses.fields(DemSettings)}


def test_static_defaults_are_the_engines_defaults():
    dem_defaults = {f.name: f.default for f in FIELDS if f.section == "dem" and f.default not in ("derived", None)}
    from lammps_inputs.settings import load_dem_settings
    from chute_core.scene import load_scene

    settings = load_dem_settings(load_scene(dict(name="s", size_ratio=2.0, f_large=0.5, angle_deg=25,
                                                 layer_height=10, initial="lnb", t_end=40, output_every=2,
                                                 dem={})))
    for name, default in dem_defaults.items():
        value = getattr(settings, name)
        assert (list(value) if isinstance(value, tuple) else value) == default, name
    from continuum.model import Numerics
    for f in dataclasses.fields(Numerics):
        assert section_fields("continuum")[f.name].default == f.default, f.name
    assert all(section_fields("params")[name].default == "derived" for name in Parameters.__dataclass_fields__)


@pytest.mark.parametrize("key, section, expected", [
    ("parms", "", "'params'"), ("continum", "", "'continuum'"), ("cells", "", "'continuum.cells'"),
    ("boxx", "dem", "'dem.box'"), ("celss", "continuum", "'continuum.cells'"), ("mu_x", "params", "'params.mu_s'"),
])
def test_an_unknown_key_is_named_with_the_nearest_valid_one(key, section, expected):
    assert expected in suggestion(key, section)
    with pytest.raises(SceneError, match=f"did you mean {expected}"):
        check_section({key: 1}, section, "s")


def test_booleans_are_not_numbers_and_integers_not_floats():
    with pytest.raises(SceneError, match="continuum.max_steps"):
        check_section({"max_steps": True}, "continuum", "s")
    with pytest.raises(SceneError, match="continuum.cells"):
        check_section({"cells": 20.0}, "continuum", "s")
    assert check_section({"cells": 20, "average": False}, "continuum", "s") == {"cells": 20, "average": False}


def test_duplicate_yaml_keys_are_refused_with_both_lines(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("name: s\nt_end: 10\nsize_ratio: 2\nt_end: 20\n")
    with pytest.raises(SceneError, match=r"line 4.*duplicate key 't_end' \(first on line 2\)") as info:
        load_yaml(path)
    assert str(path) in str(info.value)


def test_a_yaml_syntax_error_names_the_file_and_line(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("name: s\ndem:\n  box: [10, 10\n  seed: 1\n")
    with pytest.raises(SceneError, match=r"line \d+, column \d+: invalid YAML") as info:
        load_yaml(path)
    assert str(path) in str(info.value)


@pytest.mark.parametrize("text, integer, hint", [
    ("1e6", False, "write 1.0e+6 or 1000000"), ("2.5E3", False, "write 2.5e+3 or 2500"),
    ("-2e-3", False, "write -2.0e-3 or -0.002"), ("1e20", False, "write 1.0e+20"),
    ("1e6", True, "write 1000000"),
])
def test_a_number_yaml_leaves_as_text_gets_a_spelling_yaml_reads(text, integer, hint):
    import yaml

    message = number_text_hint(text, integer=integer)
    assert message.endswith(hint) and message.startswith(f"; YAML reads {text} as text")
    for spelling in message.split("write ")[1].split(" or "):
        assert yaml.safe_load(f"x: {spelling}")["x"] == float(text)


@pytest.mark.parametrize("value, integer", [("abc", False), ("12", False), (5, False), ("2.5e-3", True)])
def test_no_spelling_hint_where_none_helps(value, integer):
    assert number_text_hint(value, integer=integer) == ""


def test_did_you_mean_names_the_nearest_or_nothing():
    assert did_you_mean("widht", ("y0", "width"), "initial.sigmoid.") == "; did you mean 'initial.sigmoid.width'?"
    assert did_you_mean("zzz", ("y0", "width")) == ""
