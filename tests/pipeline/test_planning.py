"""The plan of a run (chute_workflow.planning), without Snakemake: roles, archive, inputs."""
from __future__ import annotations

import json
import shutil

import pytest
import yaml

from chute_workflow.planning import DEM_KEYS, Plan, PlanError
from tests.helpers import REPO


def config(**changes):
    base = dict(scenes=["workflow/scenes/ci/*.yaml"], rheology=[], replicas={}, dem_archive=None,
                dem_archive_only=False, results="results", one_way=True, figure_times=4,
                dem={"threads": 1, "mpi": 1, "mem_mb": 1000, "runtime_min": 20})
    return {**base, **changes}


def quiet(text):
    """Where the plan's remarks go in these tests."""


def test_ci_plan_runs_each_engine_only_where_the_scene_asks():
    plan = Plan(config(), REPO, say=quiet)
    assert set(plan.scenes) == {"ci-mono", "ci-r1.5-lnb", "ci-model-only"}
    assert set(plan.dem_scenes) == {"ci-mono", "ci-r1.5-lnb"}
    assert set(plan.continuum_scenes) == set(plan.scenes)
    assert plan.one_way_scenes == ["ci-r1.5-lnb"]  # DEM and a segregation equation
    assert plan.sources_of("ci-model-only") == ["continuum"]
    assert plan.scene_role("ci-mono") == "check" and plan.scene_role("ci-r1.5-lnb") == "held_back"
    inputs = plan.comparison_inputs("ci-r1.5-lnb")
    assert inputs["alignment"] == "results/ci-r1.5-lnb/continuum/alignment.json"
    assert "alignment" not in plan.comparison_inputs("ci-model-only")
    assert plan.dem_file("ci-mono", "profiles.csv") == "results/ci-mono/dem/profiles.csv"
    outputs = plan.final_outputs()
    assert "results/report/report.html" in outputs and "results/ci-mono/figures/v_x_profiles.png" in outputs
    assert "results/ci-mono/figures/ycom.png" not in outputs  # one species: no species-ycom figure


def archive_run(archive, name, entry, status="complete"):
    folder = archive / name
    folder.mkdir(parents=True)
    (folder / "scene.yaml").write_text(yaml.safe_dump(entry["dem_definition"], sort_keys=False))
    (folder / "run.json").write_text(json.dumps({"status": status}))


def test_an_archived_run_is_read_only_while_its_definition_is_unchanged(tmp_path):
    scenes = tmp_path / "scenes"
    shutil.copytree(REPO / "workflow/scenes/ci", scenes)
    archive = tmp_path / "archive"
    first = Plan(config(scenes=[str(scenes / "*.yaml")], dem_archive=str(archive)), tmp_path, cwd=tmp_path, say=quiet)
    assert set(first.to_archive) == {"ci-mono", "ci-r1.5-lnb"}
    archive_run(archive, "ci-mono", first.scenes["ci-mono"])
    archive_run(archive, "ci-r1.5-lnb", first.scenes["ci-r1.5-lnb"], status="failed")
    said = []
    plan = Plan(config(scenes=[str(scenes / "*.yaml")], dem_archive=str(archive)), tmp_path, cwd=tmp_path,
                say=said.append)
    assert plan.archived == ["ci-mono"] and plan.to_archive == ["ci-r1.5-lnb"]
    assert plan.dem_file("ci-mono", "benchmark") == "archive/ci-mono/dem_run.tsv"
    # a changed DEM key (not a model key) makes the archive stale, and the plan says so
    raw = yaml.safe_load((scenes / "ci-mono.yaml").read_text())
    raw["continuum"] = {"cells": 33}
    (scenes / "ci-mono.yaml").write_text(yaml.safe_dump(raw))
    assert "ci-mono" in Plan(config(scenes=[str(scenes / "*.yaml")], dem_archive=str(archive)), tmp_path,
                             cwd=tmp_path, say=quiet).archived
    raw["angle_deg"] = 26
    (scenes / "ci-mono.yaml").write_text(yaml.safe_dump(raw))
    plan = Plan(config(scenes=[str(scenes / "*.yaml")], dem_archive=str(archive)), tmp_path, cwd=tmp_path,
                say=said.append)
    assert "ci-mono" not in plan.archived and any("older scene definition" in line for line in said)
    only = Plan(config(scenes=[str(scenes / "*.yaml")], dem_archive=str(archive), dem_archive_only=True),
                tmp_path, cwd=tmp_path, say=said.append)
    assert set(only.scenes) == {"ci-model-only"}  # DEM scenes without an archived run are left out, loudly
    assert any("leaving out 2 scene(s)" in line for line in said)


def test_replica_pairs_and_their_inputs(tmp_path):
    scenes = tmp_path / "scenes"
    shutil.copytree(REPO / "workflow/scenes/ci", scenes)
    raw = yaml.safe_load((scenes / "ci-r1.5-lnb.yaml").read_text())
    raw["name"], raw["dem"]["seed"] = "ci-r1.5-lnb-seed2", raw["dem"].get("seed", 12345) + 1
    (scenes / "replica.yaml").write_text(yaml.safe_dump(raw))
    plan = Plan(config(scenes=[str(scenes / "*.yaml")], replicas={"ci-r1.5-lnb-seed2": "ci-r1.5-lnb"}),
                tmp_path, cwd=tmp_path, say=quiet)
    assert plan.scene_role("ci-r1.5-lnb-seed2") == "replica"
    assert plan.seed_pairs == {"ci-r1.5-lnb-seed2": "ci-r1.5-lnb"} and plan.unmeasured_pairs() == {}
    assert plan.seed_pair_inputs()["replica_profiles"] == ["results/ci-r1.5-lnb-seed2/dem/profiles.csv"]
    assert plan.replica_series_input("ci-r1.5-lnb")["replica_timeseries"] == \
        ["results/ci-r1.5-lnb-seed2/dem/timeseries.csv"]
    assert "results/validation/dem_noise.csv" in plan.final_outputs()
    with pytest.raises(PlanError, match="never fitted on"):
        Plan(config(scenes=[str(scenes / "*.yaml")], replicas={"ci-r1.5-lnb-seed2": "ci-r1.5-lnb"},
                    calibration={"training": ["ci-r1.5-lnb-seed2"]}), tmp_path, cwd=tmp_path, say=quiet)
    # a calibrating run scores every calibrated form on each mixture with DEM, replicas left out
    calibrating = Plan(config(scenes=[str(scenes / "*.yaml")], replicas={"ci-r1.5-lnb-seed2": "ci-r1.5-lnb"},
                              calibration={"training": ["ci-r1.5-lnb"]}), tmp_path, cwd=tmp_path, say=quiet)
    assert calibrating.closure_study_scenes() == ["ci-r1.5-lnb"]
    assert calibrating.closure_study_inputs()["dem_runs"] == ["results/ci-r1.5-lnb/dem/run.json"]
    assert "results/validation/closure_study.csv" in calibrating.final_outputs()


def test_the_dem_definition_is_what_an_archive_is_keyed_on():
    assert "dem" in DEM_KEYS and "continuum" not in DEM_KEYS and "params" not in DEM_KEYS
