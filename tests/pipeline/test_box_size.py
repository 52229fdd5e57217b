"""The DEM box-size study on synthetic runs whose differences are known: a box whose run
differs from the reference by a constant ycom shift reads that shift back, a seed pair reads
its noise, longer averaging windows lower the f_L noise of white noise as 1 / sqrt(W), and the
recommendation is the smallest box within the noise."""
import json
import math

import numpy as np
import pandas as pd
import pytest

from chute_workflow import box_size


def synthetic_run(folder, shift=0.0, noise=0.0, seed=0, cpu=100.0, t_end=500.0):
    """A DEM-like run: a linear f_L(y) and v_x(y) at every t, ycom series; `shift` moves ycom_L
    by shift * h, `noise` adds white noise to f_L."""
    rng = np.random.default_rng(seed)
    times, heights = np.arange(2.0, t_end + 1, 2.0), np.arange(0.25, 20.0, 0.5)
    rows = [dict(source="dem", t=t, y=y, phi=0.58, f_L=float(np.clip(y / 20 + noise * rng.standard_normal(), 0, 1)),
                 v_x=y) for t in times for y in heights]
    folder.mkdir(parents=True)
    pd.DataFrame(rows).to_csv(folder / "profiles.csv", index=False)
    series = pd.DataFrame({"source": "dem", "t": times, "ycom_L": 12.0 + shift * 20.0 + 0 * times,
                           "ycom_S": 8.0 + 0 * times, "v_avg": 10.0 + 0 * times})
    series.to_csv(folder / "timeseries.csv", index=False)
    (folder / "run.json").write_text(json.dumps({"cpu_s": cpu, "t_end": t_end, "n_small": 100, "n_large": 50}))
    return {"profiles": folder / "profiles.csv", "timeseries": folder / "timeseries.csv", "run": folder / "run.json"}


def test_known_differences_and_noise_are_read_back(tmp_path):
    reference = synthetic_run(tmp_path / "b20", cpu=1000.0)
    small = synthetic_run(tmp_path / "b6", shift=0.02, noise=0.1, seed=1, cpu=90.0)
    small_seed2 = synthetic_run(tmp_path / "b6s2", shift=0.02, noise=0.1, seed=2, cpu=90.0)
    boxes = [dict(scene="b20", box=20.0, **reference, replica=None),
             dict(scene="b6", box=6.0, **small, replica={k: small_seed2[k] for k in ("profiles", "timeseries")})]
    table = box_size.study(boxes, "b20", t_max=250.0).set_index("scene")
    # the reference against itself is zero; a constant ycom_L shift of 0.02 h reads back as 0.02
    assert table.loc["b20", "ycom_L_error"] == 0.0 and table.loc["b20", "reference"]
    assert table.loc["b6", "ycom_L_error"] == pytest.approx(0.02, rel=1e-6)
    assert table.loc["b6", "ycom_S_error"] == pytest.approx(0.0, abs=1e-12)
    # cost to t_max: half the run
    assert table.loc["b6", "cpu_s"] == pytest.approx(45.0) and table.loc["b20", "cpu_s"] == pytest.approx(500.0)
    # two seeds with white f_L noise 0.1 (clipped at the ends): one-run noise close to 0.1;
    # block means over W windows of 2 time units cut it by sqrt(W / 2)
    assert 0.07 < table.loc["b6", "f_L_profile_seed_noise"] < 0.11
    w2, w50 = table.loc["b6", "f_L_seed_noise_window_2"], table.loc["b6", "f_L_seed_noise_window_50"]
    assert w50 == pytest.approx(w2 / math.sqrt(25), rel=0.25)
    assert math.isnan(table.loc["b20", "ycom_L_seed_noise"])


def test_cost_is_cpu_seconds_not_the_loop_wall_time(tmp_path):
    """On a busy machine LAMMPS's loop (wall) time is several times the CPU time: the CPU time
    of the record's ledger counts, scaled to t_max."""
    run = tmp_path / "run.json"
    run.write_text(json.dumps({"cpu_s": 259.0, "lammps_loop_s": 1567.0, "t_end": 500.0, "n_small": 462, "n_large": 137}))
    assert box_size.run_cost(run, 250.0) == (pytest.approx(129.5), 599)


def test_the_recommended_box_is_the_smallest_within_the_noise():
    """Two runs that differ only by noise differ by sqrt(2) sigma: that is the limit, with sigma
    the seed noise of the largest seeded box; the reference itself is never the answer."""
    row = lambda box, error, noise: dict(box=box, reference=box == 20, **{f"{q}_error": error for q in box_size.QUANTITIES},
                                         **{f"{q}_seed_noise": noise for q in box_size.QUANTITIES})
    table = pd.DataFrame([row(6, 0.05, 0.02), row(8, 0.015, 0.012), row(10, 0.013, 0.01), row(20, 0.0, math.nan)])
    box, why = box_size.recommended_box(table)
    assert box == 10 and "10 d box" in why  # 0.013 <= sqrt(2) 0.01; 8 d's 0.015 is not
    box, why = box_size.recommended_box(table.assign(ycom_L_error=[0.05, 0.05, 0.05, 0.0]))
    assert box is None and "no box below the reference" in why
    box, why = box_size.recommended_box(table.assign(ycom_L_seed_noise=math.nan))
    assert box is None and "no box has a second seed" in why


@pytest.mark.pipeline
def test_the_pipeline_builds_the_study_from_the_archive_alone(tmp_path):
    """Three archived DEM-only scenes (6 d with a second seed, 12 d): `snakemake` makes the
    table and figure from the archive, running no DEM."""
    import yaml

    from chute_workflow.planning import DEM_KEYS
    from tests.helpers import run_snakemake

    scenes, archive = tmp_path / "scenes", tmp_path / "archive"
    scenes.mkdir()
    for name, box, seed, shift in (("bx6", 6, 1, 0.02), ("bx6-seed2", 6, 2, 0.02), ("bx12", 12, 1, 0.0)):
        scene = dict(name=name, size_ratio=1.5, f_large=0.5, angle_deg=25, layer_height=20, initial="lnb",
                     t_end=40, output_every=2, dem={"box": [box, box], "seed": seed})
        (scenes / f"{name}.yaml").write_text(yaml.safe_dump(scene))
        synthetic_run(archive / name, shift=shift, noise=0.05, seed=seed, t_end=40.0)
        (archive / name / "scene.yaml").write_text(yaml.safe_dump({k: scene[k] for k in DEM_KEYS if k in scene}))
        run = json.loads((archive / name / "run.json").read_text())
        (archive / name / "run.json").write_text(json.dumps({**run, "status": "complete"}))
    config = tmp_path / "config.yaml"
    config.write_text(yaml.safe_dump({
        "scenes": [str(scenes / "*.yaml")], "replicas": {"bx6-seed2": "bx6"}, "results": "results",
        "dem_archive": str(archive), "dem_archive_only": True, "one_way": False,
        "box_study": {"boxes": {"bx6": 6, "bx12": 12}, "reference": "bx12", "t_max": 30}}))
    done = run_snakemake("results/validation/dem_box_size.csv", "results/validation/dem_box_size.png",
                         "--cores", "1", "--configfile", str(config), workdir=tmp_path)
    assert "dem_run" not in done.stdout + done.stderr
    table = pd.read_csv(tmp_path / "results/validation/dem_box_size.csv").set_index("scene")
    assert list(table.index) == ["bx6", "bx12"] and table.loc["bx6", "ycom_L_error"] == pytest.approx(0.02, rel=1e-6)
    assert table.loc["bx6", "f_L_profile_seed_noise"] > 0 and math.isnan(table.loc["bx12", "f_L_profile_seed_noise"])
    assert (tmp_path / "results/validation/dem_box_size.png").stat().st_size > 10_000


def test_cost_to_steady_scales_the_cost_per_time_unit_and_the_recommended_box_is_marked():
    row = lambda box, error, noise, cpu: dict(box=box, reference=box == 20, cpu_s=cpu, t_max=500.0,
                                              **{f"{q}_error": error for q in box_size.QUANTITIES},
                                              **{f"{q}_seed_noise": noise for q in box_size.QUANTITIES})
    table = pd.DataFrame([row(8, 0.05, 0.02, 100.0), row(10, 0.013, 0.01, 250.0), row(20, 0.0, math.nan, 2000.0)])
    costed = box_size.with_cost_to_steady(table, t_steady=3000.0).set_index("box")
    assert costed.loc[20, "cpu_s_per_time_unit"] == pytest.approx(4.0)
    assert costed.loc[20, "cpu_s_to_steady"] == pytest.approx(12000.0)
    marked, why = box_size.with_recommendation(table)
    assert list(marked["recommended"]) == [False, True, False] and "10 d box" in why


def test_the_model_settles_a_thinner_layer_sooner():
    """t_steady from the model (the cost estimate's clock): finite, and shorter for a thinner
    layer (segregation and diffusion both cross a shorter distance)."""
    scene = dict(name="thin", size_ratio=1.5, f_large=0.5, angle_deg=25, layer_height=10, initial="lnb",
                 t_end=10, output_every=2, continuum={"cells": 60}, dem={"box": [10, 10]})
    thin, closures = box_size.model_settling_time(scene)
    thick, _ = box_size.model_settling_time({**scene, "layer_height": 16})
    assert 0 < thin < thick < box_size.STEADY_T_END and closures["set"] == "calibrated"


def test_each_error_carries_sqrt2_sigma_of_its_own_seed_or_of_the_largest_smaller_seeded_box():
    row = lambda box, noise: dict(box=box, reference=box == 20, **{f"{q}_error": 0.01 for q in box_size.QUANTITIES},
                                  **{f"{q}_seed_noise": noise for q in box_size.QUANTITIES})
    table = box_size.with_error_uncertainty(pd.DataFrame([row(4, math.nan), row(6, 0.02), row(10, 0.01),
                                                          row(14, math.nan), row(20, math.nan)])).set_index("box")
    assert table.loc[6, "ycom_L_error_uncertainty"] == pytest.approx(math.sqrt(2) * 0.02)
    assert table.loc[14, "v_x_profile_error_uncertainty"] == pytest.approx(math.sqrt(2) * 0.01)  # the 10 d box's
    assert table.loc[20, "f_L_profile_error_uncertainty"] == 0.0
    assert math.isnan(table.loc[4, "ycom_S_error_uncertainty"])  # smaller than any seeded box: unknown
