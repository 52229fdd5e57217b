"""The bad-input catalogue: every case is refused when the workflow plans the run, before any
job, by name. Each case is a scene (or config) a user could write; the plan's check is the
one `snakemake` runs at load (chute_workflow.planning), and a sample goes through the real
`snakemake -n` as well: non-zero exit, no traceback, the scene file and the field named."""
from __future__ import annotations

import copy

import pytest
import yaml

from chute_workflow.planning import Plan, PlanError, check_config_files, check_config_keys, check_scene_file
from tests.helpers import REPO, run_snakemake

BASE = {"name": "bad", "size_ratio": 2.0, "f_large": 0.5, "angle_deg": 25, "layer_height": 10,
        "initial": "lnb", "t_end": 40, "output_every": 2, "continuum": {"cells": 20},
        "dem": {"box": [6, 6], "seed": 7}}
DELETE = object()


def changed(**changes) -> dict:
    """BASE with top-level keys replaced (DELETE removes one); `continuum`, `dem` and `params`
    given as dicts are merged into BASE's (a non-dict replaces the section)."""
    scene = copy.deepcopy(BASE)
    for key, value in changes.items():
        if value is DELETE:
            scene.pop(key, None)
        elif isinstance(value, dict) and isinstance(scene.get(key), dict):
            scene[key] = {**scene[key], **value}
        else:
            scene[key] = value
    return scene


SIGMOID = {"y0": 5, "width": 1, "f_bottom": 0, "f_top": 1}
# (id, scene mapping, the field the message must name)
SCENE_CASES = [
    ("name-missing", changed(name=DELETE), "name"),
    ("name-space", changed(name="a b"), "name"),
    ("name-number", changed(name=5), "name"),
    ("r-below-1", changed(size_ratio=0.5), "size_ratio"),
    ("r-string", changed(size_ratio="big"), "size_ratio"),
    ("r-above-10", changed(size_ratio=11), "size_ratio"),
    ("r-bool", changed(size_ratio=True), "size_ratio"),
    ("r-missing", changed(size_ratio=DELETE), "size_ratio"),
    ("r-outside-g-table", changed(size_ratio=4.0), "size_ratio"),
    ("f-negative", changed(f_large=-0.1), "f_large"),
    ("f-above-1", changed(f_large=1.5), "f_large"),
    ("f-string", changed(f_large="half"), "f_large"),
    ("angle-0", changed(angle_deg=0), "angle_deg"),
    ("angle-90", changed(angle_deg=90), "angle_deg"),
    ("angle-negative", changed(angle_deg=-5), "angle_deg"),
    ("angle-nan", changed(angle_deg=float("nan")), "angle_deg"),
    ("height-0", changed(layer_height=0), "layer_height"),
    ("height-negative", changed(layer_height=-3), "layer_height"),
    ("height-1e6", changed(layer_height=1e6), "layer_height"),
    ("initial-unknown", changed(initial="sideways"), "initial"),
    ("initial-one-layer", changed(initial=["L"]), "initial"),
    ("initial-no-small-layer", changed(initial=["L", "L"]), "initial"),
    ("initial-no-large-layer", changed(initial="SS"), "initial"),
    ("sigmoid-string-y0", changed(initial={"sigmoid": {**SIGMOID, "y0": "a"}}), "initial.sigmoid.y0"),
    ("sigmoid-missing-keys", changed(initial={"sigmoid": {"y0": 1}}), "initial.sigmoid"),
    ("sigmoid-zero-width", changed(initial={"sigmoid": {**SIGMOID, "width": 0}}), "initial.sigmoid.width"),
    ("sigmoid-f-top-2", changed(initial={"sigmoid": {**SIGMOID, "f_top": 2}}), "initial.sigmoid.f_top"),
    ("profile-csv-missing", changed(initial={"profile_csv": "no_such.csv"}), "initial.profile_csv"),
    ("initial-missing", changed(initial=DELETE), "initial"),
    ("t-end-0", changed(t_end=0), "t_end"),
    ("t-end-string", changed(t_end="long"), "t_end"),
    ("t-end-missing", changed(t_end=DELETE), "t_end"),
    ("output-0", changed(output_every=0), "output_every"),
    ("output-above-t-end", changed(output_every=50), "output_every"),
    ("output-not-dem-multiple", changed(output_every=0.25), "output_every"),
    ("typo-params", changed(parms={"c": 1}), "parms"),
    ("typo-continuum", changed(continum={"cells": 20}), "continum"),
    ("cells-at-top", changed(cells=20), "cells"),
    ("box-at-top", changed(box=[6, 6]), "box"),
    ("unknown-top", changed(notes="x"), "notes"),
    ("params-list", changed(params=[1, 2]), "params"),
    ("continuum-number", changed(continuum=5), "continuum"),
    ("dem-string", changed(dem="yes"), "dem"),
    ("params-unknown", changed(params={"mu_x": 1}), "params.mu_x"),
    ("params-b-negative", changed(params={"b": -1}), "params.b"),
    ("params-c-zero", changed(params={"c": 0}), "params.c"),
    ("params-k-minus-1", changed(params={"k": -1}), "params.k"),
    ("params-mu-m-below-mu-s", changed(params={"mu_m": 0.1}), "params.mu_m"),
    ("params-a-too-large", changed(params={"a": 5}), "params.a"),
    ("params-phi-max-1.2", changed(params={"phi_max": 1.2}), "params.phi_max"),
    ("params-c-string", changed(params={"c": "fast"}), "params.c"),
    ("closures-unknown-set", changed(closures="placeholders"), "closures"),
    ("closures-number", changed(closures=3), "closures"),
    ("form-unknown", changed(segregation_form="fastest"), "segregation_form"),
    ("form-number", changed(segregation_form=2), "segregation_form"),
    ("form-paper-plus-other", changed(segregation_form="paper+asymmetric"), "segregation_form"),
    ("form-twice", changed(segregation_form="asymmetric+asymmetric"), "segregation_form"),
    ("params-k-without-its-form", changed(closures="paper", params={"k": 0.5}), "params.k"),
    ("params-q-in-another-form", changed(segregation_form="asymmetric", params={"q": 1}), "params.q"),
    ("params-q-too-large", changed(segregation_form="size_ratio", params={"q": 9}), "params.q"),
    ("params-n-phi-negative", changed(segregation_form="packing_drag", params={"n_phi": -1}), "params.n_phi"),
    ("params-ell-negative", changed(segregation_form="surface_bounded", params={"ell": -0.5}), "params.ell"),
    ("params-beta-negative", changed(params={"beta": -0.1}), "params.beta"),
    ("params-I0-zero", changed(params={"I0": 0}), "params.I0"),
    ("params-mu-s-negative", changed(params={"mu_s": -0.3}), "params.mu_s"),
    ("params-R1-zero", changed(params={"R1": 0}), "params.R1"),
    ("params-R2-string", changed(params={"R2": "x"}), "params.R2"),
    ("cells-1", changed(continuum={"cells": 1}), "continuum.cells"),
    ("cells-float", changed(continuum={"cells": 2.5}), "continuum.cells"),
    ("cells-bool", changed(continuum={"cells": True}), "continuum.cells"),
    ("rtol-0", changed(continuum={"rtol": 0}), "continuum.rtol"),
    ("rtol-1", changed(continuum={"rtol": 1}), "continuum.rtol"),
    ("atol-negative", changed(continuum={"atol": -1}), "continuum.atol"),
    ("eps-0", changed(continuum={"eps": 0}), "continuum.eps"),
    ("phi-min-0", changed(continuum={"phi_min": 0}), "continuum.phi_min"),
    ("average-string", changed(continuum={"average": "yes"}), "continuum.average"),
    ("first-step-0", changed(continuum={"first_step": 0}), "continuum.first_step"),
    ("solid-volume-negative", changed(continuum={"solid_volume_per_area": -1}), "continuum.solid_volume_per_area"),
    ("max-steps-bool", changed(continuum={"max_steps": True}), "continuum.max_steps"),
    ("max-steps-0", changed(continuum={"max_steps": 0}), "continuum.max_steps"),
    ("wall-limit-0", changed(continuum={"wall_limit_s": 0}), "continuum.wall_limit_s"),
    ("memory-limit-0", changed(continuum={"memory_limit_gb": 0}), "continuum.memory_limit_gb"),
    ("scheme-unknown", changed(continuum={"scheme": "weno"}), "continuum.scheme"),
    ("outputs-beyond-memory", changed(t_end=1e6, output_every=2, continuum={"cells": 400}), "continuum.memory_limit_gb"),
    ("phi-min-above-phi-max", changed(continuum={"phi_min": 0.6}), "continuum.phi_min"),
    ("continuum-unknown", changed(continuum={"stepper": "rk4"}), "continuum.stepper"),
    ("continuum-typo", changed(continuum={"celss": 20}), "continuum.celss"),
    ("prescribed-number", changed(continuum={"prescribed_velocity": 5}), "continuum.prescribed_velocity"),
    ("box-below-2dL", changed(dem={"box": [3, 20]}), "dem.box"),
    ("box-string", changed(dem={"box": "big"}), "dem.box"),
    ("box-1e5", changed(dem={"box": [1e5, 1e5]}), "dem.box"),
    ("box-one-number", changed(dem={"box": [10]}), "dem.box"),
    ("too-many-spheres", changed(layer_height=900, dem={"box": [200, 200]}), "dem.box"),
    ("seed-negative", changed(dem={"seed": -1}), "dem.seed"),
    ("seed-float", changed(dem={"seed": 1.5}), "dem.seed"),
    ("seed-bool", changed(dem={"seed": True}), "dem.seed"),
    ("contact-unknown", changed(dem={"contact": "hertz"}), "dem.contact"),
    ("kn-0", changed(dem={"kn": 0}), "dem.kn"),
    ("kt-ratio-2", changed(dem={"kt_ratio": 2}), "dem.kt_ratio"),
    ("friction-negative", changed(dem={"friction": -0.1}), "dem.friction"),
    ("restitution-1.5", changed(dem={"restitution": 1.5}), "dem.restitution"),
    ("restitution-0", changed(dem={"restitution": 0}), "dem.restitution"),
    ("tangential-damping-2", changed(dem={"tangential_damping": 2}), "dem.tangential_damping"),
    ("dt-too-large", changed(dem={"dt": 0.01}), "dem.dt"),
    ("dt-not-dividing", changed(dem={"dt": 0.00015}), "dem.dt"),
    ("restart-not-multiple", changed(dem={"restart_every": 3}), "dem.restart_every"),
    ("snapshots-not-multiple", changed(dem={"snapshots_every": 0.00003}), "dem.snapshots_every"),
    ("t-settle-0", changed(dem={"t_settle": 0}), "dem.t_settle"),
    ("bin-width-0", changed(dem={"bin_width": 0}), "dem.bin_width"),
    ("bin-width-above-quarter", changed(dem={"bin_width": 5}), "dem.bin_width"),
    ("packing-0.9", changed(dem={"packing_fraction": 0.9}), "dem.packing_fraction"),
    ("base-jitter-2", changed(dem={"base_jitter": 2}), "dem.base_jitter"),
    ("min-flow-negative", changed(dem={"min_flow_velocity": -1}), "dem.min_flow_velocity"),
    ("flow-check-0", changed(dem={"flow_check_time": 0}), "dem.flow_check_time"),
    ("thermo-not-multiple", changed(dem={"thermo_every": 0.00001}), "dem.thermo_every"),
    ("diagnostics-string", changed(dem={"diagnostics": "yes"}), "dem.diagnostics"),
    ("size-spread-0.5", changed(dem={"size_spread": 0.5}), "dem.size_spread"),
    ("diffusion-negative", changed(dem={"diffusion_from": -1}), "dem.diffusion_from"),
    ("diffusion-too-late", changed(dem={"diffusion_from": 39}), "dem.diffusion_from"),
    ("diffusion-string", changed(dem={"diffusion_from": "late"}), "dem.diffusion_from"),
    ("neighbor-unknown", changed(dem={"neighbor": "nsq"}), "dem.neighbor"),
    ("dem-unknown", changed(dem={"wall": True}), "dem.wall"),
    ("dem-typo", changed(dem={"boxx": [6, 6]}), "dem.boxx"),
    ("nothing-to-run", changed(continuum=DELETE, dem=DELETE), "neither 'dem' nor 'continuum'"),
]
# (id, file text, what the message must say besides the file)
TEXT_CASES = [
    ("duplicate-key", yaml.safe_dump(BASE, sort_keys=False) + "t_end: 80\n", "duplicate key 't_end'"),
    ("duplicate-nested-key", yaml.safe_dump(BASE, sort_keys=False).replace("seed: 7", "seed: 7\n  seed: 8"),
     "duplicate key 'seed'"),
    ("syntax-bracket", "name: bad\ndem:\n  box: [6, 6\n  seed: 7\n", "invalid YAML"),
    ("syntax-indent", "name: bad\n size_ratio: 2\nf_large: 0.5\n", "invalid YAML"),
    ("tab-indent", "name: bad\ndem:\n\tbox: [6, 6]\n", "invalid YAML"),
    ("a-list", "- name: bad\n", "must hold a mapping"),
    ("empty-file", "", "must hold a mapping"),
]


@pytest.mark.parametrize("scene, field", [pytest.param(s, f, id=i) for i, s, f in SCENE_CASES])
def test_a_bad_scene_is_refused_naming_its_file_and_field(tmp_path, scene, field):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(scene, sort_keys=False))
    with pytest.raises(PlanError) as info:
        check_scene_file(path)
    message = str(info.value)
    assert str(path) in message and field in message, message


@pytest.mark.parametrize("text, words", [pytest.param(t, w, id=i) for i, t, w in TEXT_CASES])
def test_a_bad_scene_file_is_refused_naming_the_file_and_line(tmp_path, text, words):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(PlanError) as info:
        check_scene_file(path)
    message = str(info.value)
    assert str(path) in message and words in message, message
    if "YAML" in words or "duplicate" in words:
        assert "line" in message


CONFIG = {"scenes": ["workflow/scenes/ci/*.yaml"], "results": "results"}
CONFIG_CASES = [
    ("typo-scenes", {"scene": ["x"], "results": "r"}, "did you mean 'scenes'"),
    ("typo-dem-threads", {**CONFIG, "dem": {"thread": 2}}, "did you mean 'dem.threads'"),
    ("typo-calibration", {**CONFIG, "calibraton": {"training": ["x"]}}, "did you mean 'calibration'"),
]


@pytest.mark.parametrize("config, words", [pytest.param(c, w, id=i) for i, c, w in CONFIG_CASES])
def test_an_unknown_config_key_is_named_with_the_nearest_one(config, words):
    with pytest.raises(PlanError, match=words.replace(".", r"\.")):
        check_config_keys(config, REPO / "workflow/schemas/config.schema.yaml")


def test_a_duplicate_config_key_names_the_config_file_and_line(tmp_path):
    path = tmp_path / "config.yaml"
    path.write_text("scenes: [a]\nresults: r\nresults: s\n")
    with pytest.raises(PlanError, match=r"line 3.*duplicate key 'results'") as info:
        check_config_files([path])
    assert str(path) in str(info.value)


def full_config(**changes):
    config = dict(scenes=["workflow/scenes/ci/*.yaml"], rheology=[], replicas={}, dem_archive=None,
                  dem_archive_only=False, results="results", one_way=True, figure_times=4,
                  dem={"threads": 1, "mpi": 1, "mem_mb": 1000, "runtime_min": 20})
    return {**config, **changes}


@pytest.mark.parametrize("changes, words", [
    pytest.param({"scenes": ["workflow/scenes/none/*.yaml"]}, "matches no scene file", id="no-scene-files"),
    pytest.param({"replicas": {"ci-mono": "ci-r1.5-lnb"}}, "another DEM seed", id="replica-not-a-replica"),
    pytest.param({"replicas": {"nope": "ci-mono"}}, "must be a scene", id="replica-unknown"),
    pytest.param({"calibration": {"training": ["ci-model-only"]}}, "with dem and continuum", id="training-no-dem"),
    pytest.param({"calibration": {"training": ["ci-r1.5-lnb"], "forms": {"paper": ["c", "k"]}}},
                 r"calibration.forms.paper.*cannot fit \['k'\]", id="form-fits-another-forms-constant"),
    pytest.param({"calibration": {"training": ["ci-r1.5-lnb"], "forms": {"paper": ["c"], "asymmetric": ["c", "k"]}}},
                 "two or more training scenes", id="forms-need-cross-validation"),
    pytest.param({"rheology": ["workflow/scenes/ci/ci-model-only.yaml"]}, "must also be in 'scenes'",
                 id="rheology-without-dem"),
])
def test_an_inconsistent_config_is_refused_before_any_job(changes, words):
    with pytest.raises(PlanError, match=words):
        Plan(full_config(**changes), REPO, say=lambda text: None)


def test_catalogue_covers_every_field_and_is_large():
    from chute_core.fields import FIELDS

    cases = len(SCENE_CASES) + len(TEXT_CASES) + len(CONFIG_CASES) + 1 + 5
    assert cases >= 80
    named = {field for _, _, field in SCENE_CASES}
    untested = [f.path for f in FIELDS if not any(n == f.path or n.startswith(f.path + ".") for n in named)]
    # the closure constants without a single-field range are checked by type only (params-c-string)
    assert set(untested) <= {"params.A", "params.B", "params.c1", "params.c2", "params.a0", "params.a1"}, untested


@pytest.mark.pipeline
@pytest.mark.parametrize("scene, field", [
    pytest.param(changed(continuum={"cells": 1}), "continuum.cells", id="cli-cells"),
    pytest.param(changed(dem={"kn": 0}), "dem.kn", id="cli-dem-kn"),
    pytest.param(changed(parms={"c": 1}), "did you mean 'params'", id="cli-typo-section"),
    pytest.param(changed(initial=["L", "L"]), "initial", id="cli-layers"),
])
def test_snakemake_refuses_a_bad_scene_at_load_without_a_traceback(tmp_path, scene, field):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(scene, sort_keys=False))
    config = tmp_path / "config.yaml"
    config.write_text(yaml.safe_dump({"scenes": [str(path)], "results": str(tmp_path / "results")}))
    done = run_snakemake("-n", "--configfile", str(config), workdir=tmp_path, check=False, timeout=120)
    output = done.stdout + done.stderr
    assert done.returncode != 0
    assert "Traceback" not in output
    assert str(path) in output and field in output, output[-2000:]


@pytest.mark.pipeline
def test_snakemake_names_the_line_of_a_duplicate_key(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(BASE, sort_keys=False) + "t_end: 80\n")
    config = tmp_path / "config.yaml"
    config.write_text(yaml.safe_dump({"scenes": [str(path)], "results": str(tmp_path / "results")}))
    done = run_snakemake("-n", "--configfile", str(config), workdir=tmp_path, check=False, timeout=120)
    output = done.stdout + done.stderr
    assert done.returncode != 0 and "Traceback" not in output
    assert str(path) in output and "duplicate key 't_end'" in output and "line" in output
