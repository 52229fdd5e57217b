"""The validation campaign and the closure sets: the calibration starts from the paper set and
never from the packaged calibrated one, records where its values came from, writes the packaged
set from the same mapping, and every model run of a calibrating config uses that calibration."""
import pandas as pd
import pytest
import yaml
from pathlib import Path

import continuum
import continuum.parameters
from chute_workflow.model_scene import prepare
from continuum.parameters import read_calibration
from tests.helpers import REPO, workflow_script
from tests.pipeline.test_calibrate import synthetic_training

calibrate = workflow_script("calibrate")


def test_recovers_the_drag_coefficient_without_the_packaged_set(tmp_path, monkeypatch):
    """With the packaged set gone, the calibration still runs and recovers c from 'DEM' made on
    the paper set: none of its model runs started from a previous calibration."""
    monkeypatch.setattr(continuum.parameters, "PACKAGED_CALIBRATION", "closure_sets/no-such-set.yaml")
    case = synthetic_training(tmp_path, {"c": 5.0})
    out, package = tmp_path / "calibration.yaml", tmp_path / "calibrated.yaml"
    measured = {"table": "rheology_fit.csv", "layers": ["mono-theta25"]}
    calibrate.main([case], {}, out, tmp_path / "trace.csv", forms={"paper": ["c"]}, max_evaluations=40,
                   measured_from=measured, package=(package, "somewhere/calibration.yaml"))
    result = yaml.safe_load(out.read_text())
    assert result["closures"] == "paper"
    assert result["params"]["c"] == pytest.approx(5.0, rel=0.03)
    assert result["ycom_change_rms_error"] < 2e-3 and result["training"] == [case["name"]]
    dem = result["provenance"]["training_dem"][case["name"]]
    assert dem["run"] == str(case["dem_run"]) and dem["profiles_sha256"] == calibrate.sha256(case["dem_profiles"])
    assert result["provenance"]["measured"] == measured and result["provenance"]["date"] and result["provenance"]["commit"]
    # the packaged set is the same mapping, and reads back as the calibration's values
    assert package.read_text() == calibrate.closure_set_text(out.read_text(), "somewhere/calibration.yaml")
    packaged = read_calibration(package.read_text(), "calibrated", str(package))
    assert dict(packaged.values) == result["params"]
    assert packaged.provenance["calibration"] == "somewhere/calibration.yaml"


def test_a_training_scene_naming_another_set_is_refused(tmp_path):
    case = synthetic_training(tmp_path, {"c": 3.0})
    scene = yaml.safe_load(case["scene"].read_text())
    case["scene"].write_text(yaml.safe_dump(dict(scene, closures="calibrated")))
    with pytest.raises(ValueError, match="starts from 'paper'"):
        calibrate.main([case], {}, tmp_path / "c.yaml", tmp_path / "t.csv", max_evaluations=4)


def test_measurement_provenance_names_layers_and_errors(tmp_path):
    table = tmp_path / "rheology_fit.csv"
    pd.DataFrame({"parameter": ["a", "b"], "fitted": [0.08, 0.04], "std_error": [0.01, 0.001],
                  "n_points": [201, 86], "angles_deg": ["21 22", "22"]}).to_csv(table, index=False)
    provenance = calibrate.measurement_provenance(str(table), {"b": 0.04}, ["mono-theta21", "mono-theta22"])
    assert provenance["b"] == {"std_error": 0.001, "n_points": 86, "angles_deg": "22"}
    assert "a" not in provenance and provenance["layers"] == ["mono-theta21", "mono-theta22"]
    assert provenance["table_sha256"] == calibrate.sha256(table)
    assert calibrate.measurement_provenance(str(table), {}, []) == {}


def test_every_model_run_of_a_calibrating_config_uses_that_calibration(tmp_path):
    """The model scene names the config's calibration file as the closure set (not the packaged
    copy of an earlier one); a scene that names its own set keeps it; params stay on top."""
    calibration = tmp_path / "calibration.yaml"
    calibration.write_text(yaml.safe_dump({"params": {"c": 1.5, "a": 0.05}, "closures": "paper"}))
    scene = dict(name="s", size_ratio=1.5, f_large=0.5, angle_deg=25, layer_height=10, initial="lnb",
                 t_end=10, output_every=2, continuum={"cells": 20}, params={"c": 2.0})
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(scene))
    raw, _ = prepare(path, tmp_path / "initial.csv", closures=str(calibration))
    assert raw["closures"] == str(calibration) and raw["params"] == {"c": 2.0}
    params = continuum.parameters.parameters_for(continuum.load_scene(raw))
    assert (params.c, params.a, params.b) == (2.0, 0.05, continuum.parameters.Parameters().b)
    path.write_text(yaml.safe_dump(dict(scene, closures="paper")))
    assert prepare(path, tmp_path / "initial.csv", closures=str(calibration))[0]["closures"] == "paper"
    # a calibration the scene names beside itself still resolves once the prepared scene is elsewhere
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "own.yaml").write_text(calibration.read_text())
    beside = tmp_path / "scenes" / "s.yaml"
    beside.write_text(yaml.safe_dump(dict(scene, closures="own.yaml")))
    raw, _ = prepare(beside, tmp_path / "initial.csv")
    assert Path(raw["closures"]) == tmp_path / "scenes" / "own.yaml"
    assert continuum.parameters.parameters_for(continuum.load_scene(raw)).a == 0.05


def test_report_names_each_model_runs_closure_set(tmp_path):
    """The report's scene section says which set each model run used, from its run.json."""
    html_report = workflow_script("html_report")
    scene = dict(name="s1", size_ratio=1.0, f_large=0.0, angle_deg=25, layer_height=8, initial="mixed",
                 t_end=2, output_every=2, continuum={"cells": 10, "average": False})
    continuum.run_scene(scene, tmp_path / "s1/continuum")
    continuum.run_scene(dict(scene, closures="paper", params={"c": 2.0}), tmp_path / "s1/continuum_oneway")
    text = html_report.closures_used(tmp_path / "s1")
    assert "continuum: closure set <b>calibrated</b> (continuum/closure_sets/calibrated.yaml; calibrated " in text
    assert "continuum_oneway: closure set <b>paper</b>" in text and "scene overrides: c = 2" in text
    assert html_report.closures_used(tmp_path / "no-such-scene") == ""


def test_committed_default_run_is_of_the_packaged_calibration():
    """docs/default_run (the README's numbers) names each model run's closure set; a run on
    `calibrated` must have the packaged set's form, constants and calibration date, else the
    committed default run is of an older calibration: rerun `make run && make docs`."""
    docs = workflow_script("default_run_docs")
    table = pd.read_csv(REPO / "docs/default_run/summary.csv")
    stale = "docs/default_run is stale (an older calibration, or none named): run `make run && make docs`"
    assert "closure_set" in table and table["closure_set"].notna().all(), stale
    packaged = yaml.safe_load((Path(continuum.parameters.__file__).parent
                               / continuum.parameters.PACKAGED_CALIBRATION).read_text())
    runs = table[table["closure_set"] == "calibrated"]
    assert len(runs), "the default run names no model run on the set `calibrated`"
    for row in runs.itertuples():
        constants = docs.parse_constants(row.closure_constants)
        assert constants.keys() == packaged["params"].keys(), f"{row.scene} {row.model}: {stale}"
        for name, value in packaged["params"].items():
            assert constants[name] == pytest.approx(value, rel=1e-5), f"{row.scene} {row.model} {name}: {stale}"
        assert row.closure_form == packaged.get("form", "paper"), f"{row.scene} {row.model}: {stale}"
        assert row.calibration_date == packaged["provenance"]["date"], f"{row.scene} {row.model}: {stale}"
