"""One self-contained HTML page: scene list, metrics table, error against run time, and every
figure with its caption (the same captions as `snakemake --report`)."""
import base64
import html
import json
from pathlib import Path

import pandas as pd
import yaml


def image(path: str) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode()
    return f'<img src="data:image/png;base64,{data}" style="max-width:48%;margin:4px">'


def caption(report_dir: Path, name: str) -> str:
    text = (report_dir / f"{name}.rst").read_text()
    return f"<p class=caption>{html.escape(' '.join(text.split()))}</p>"


def table(path) -> str:
    return pd.read_csv(path).to_html(index=False, float_format=lambda v: f"{v:.4g}", na_rep="")


def validation_section(files: dict, report_dir: Path) -> list:
    """Rheology check, solids-fraction check, calibration, validation table and seed-to-seed
    DEM noise, where this config made them."""
    parts = []
    if "rheology_figure" in files:
        parts += ["<h2>DEM rheology against the published one</h2>", caption(report_dir, "rheology_fit"),
                  image(files["rheology_figure"]), table(files["rheology_table"])]
    if "solids_fraction_figure" in files:
        parts += ["<h2>Solids fraction of the mixture: DEM against g(f_L)</h2>",
                  caption(report_dir, "solids_fraction_check"), image(files["solids_fraction_figure"]),
                  table(files["solids_fraction_table"])]
    if "validation_table" in files:
        calibration = yaml.safe_load(Path(files["calibration"]).read_text())
        fitted = ", ".join(f"{name} = {calibration['params'][name]:.4g}" for name in calibration["fitted"])
        frozen = ", ".join(calibration["frozen_from_measurement"]) or "none"
        parts += ["<h2>Validation: calibrated on training scenes, tested on held-back scenes</h2>",
                  caption(report_dir, "validation_metrics"),
                  f"<p>Training scenes: {html.escape(', '.join(calibration['training']))}. Fitted: "
                  f"{html.escape(fitted)}; frozen from DEM measurement: {html.escape(frozen)}.</p>",
                  table(files["validation_table"])]
    if "dem_noise" in files:
        parts += ["<h2>Seed-to-seed DEM noise</h2>", caption(report_dir, "dem_noise"), table(files["dem_noise"])]
    return parts


def closures_used(scene_dir: Path) -> str:
    """Which closure set each model run of a scene used, and where its values came from (run.json)."""
    lines = []
    for model in ("continuum", "continuum_oneway"):
        run = scene_dir / model / "run.json"
        if not run.is_file():
            continue
        closures = json.loads(run.read_text()).get("closures", {})
        made = closures.get("provenance", {}).get("provenance", {})
        origin = f"; calibrated {made['date']} at commit {made['commit'][:12]}" if "date" in made else ""
        overrides = ", ".join(f"{k} = {v:g}" for k, v in closures.get("overrides", {}).items()) or "none"
        lines.append(f"{model}: closure set <b>{html.escape(str(closures.get('set', 'not recorded')))}</b> "
                     f"({html.escape(closures.get('source', '') + origin)}); scene overrides: {html.escape(overrides)}")
    return f"<p>Model runs: {'<br>'.join(lines)}</p>" if lines else ""


def main(metrics_csv, runtime_csv, runtime_png, figures, report_dir, out, validation=None):
    report_dir = Path(report_dir)
    parts = ["<!doctype html><html><head><meta charset=utf-8><title>chute-seg validation report</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse;"
             "font-size:12px}td,th{border:1px solid #ccc;padding:2px 6px}.caption{font-size:13px;color:#333}"
             "</style></head><body><h1>chute-seg validation report</h1>",
             caption(report_dir, "workflow"),
             "<h2>Metrics (all scenes)</h2>", caption(report_dir, "metrics"),
             table(metrics_csv),
             "<h2>Error against run time</h2>", caption(report_dir, "error_vs_runtime"), image(runtime_png),
             table(runtime_csv), *validation_section(validation or {}, report_dir)]
    by_scene = {}
    for path in figures:
        by_scene.setdefault(Path(path).parent.parent.name, []).append(path)
    for scene, paths in sorted(by_scene.items()):
        parts += [f"<h2>Scene {html.escape(scene)}</h2>", closures_used(Path(paths[0]).parent.parent)]
        for path in paths:
            parts.append(f"<div>{image(path)}{caption(report_dir, Path(path).stem)}</div>")
    parts.append("</body></html>")
    Path(out).write_text("\n".join(parts))


if __name__ == "__main__":
    validation_keys = ("rheology_table", "rheology_figure", "calibration", "validation_table", "dem_noise",
                       "solids_fraction_table", "solids_fraction_figure")
    main(snakemake.input.metrics, snakemake.input.table, snakemake.input.figure, snakemake.input.figures,
         snakemake.params.report_dir, snakemake.output[0],
         {key: snakemake.input[key] for key in validation_keys if key in snakemake.input.keys()})
