"""The HTML report holds every figure with its caption, the metrics and, where the config made
them, the rheology and solids-fraction checks, the validation table with the training scenes
named, and the seed-to-seed DEM noise."""
import importlib.util

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from tests.helpers import REPO  # noqa: E402

spec = importlib.util.spec_from_file_location("html_report", REPO / "workflow/scripts/html_report.py")
html_report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(html_report)


def png(path):
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    fig.savefig(path)
    plt.close(fig)
    return str(path)


def test_report_sections(tmp_path):
    metrics = tmp_path / "metrics.csv"
    pd.DataFrame({"scene": ["s1"], "quantity": ["ycom_L"], "error": [0.0123]}).to_csv(metrics, index=False)
    runtime = tmp_path / "runtime.csv"
    pd.DataFrame({"scene": ["s1"], "dem_wall_s": [12.0]}).to_csv(runtime, index=False)
    figures = [png(tmp_path / "s1" / "figures" / f"{name}.png") for name in ("ycom", "f_L_profiles")]
    calibration = tmp_path / "calibration.yaml"
    calibration.write_text(yaml.safe_dump({"params": {"c": 1.7, "a": 0.05}, "fitted": ["c"], "training": ["s1"],
                                           "frozen_from_measurement": ["a"]}))
    validation = {"rheology_figure": png(tmp_path / "rheology.png"), "rheology_table": str(runtime),
                  "calibration": str(calibration), "validation_table": str(metrics), "dem_noise": str(runtime),
                  "solids_fraction_figure": png(tmp_path / "sfc.png"), "solids_fraction_table": str(runtime)}
    out = tmp_path / "report.html"
    html_report.main(metrics, runtime, png(tmp_path / "evr.png"), figures, REPO / "workflow/report", out, validation)
    text = out.read_text()
    assert text.count("<img") == 2 + 1 + 1 + 1  # scene figures, error vs runtime, rheology, solids fraction
    assert "Seed-to-seed DEM noise" in text and "g(f_L)" in text
    assert "Scene s1" in text and "0.0123" in text
    assert "Training scenes: s1" in text and "c = 1.7" in text and "frozen from DEM measurement: a" in text
    assert "centre-of-mass height" in text.lower()  # the ycom caption is there
