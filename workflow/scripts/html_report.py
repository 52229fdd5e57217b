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
    return html_table(pd.read_csv(path))


def html_table(frame: pd.DataFrame) -> str:
    return frame.to_html(index=False, float_format=lambda v: f"{v:.4g}", na_rep="")


COSTS = ["dem_atoms", "dem_box", "dem_wall_s", "dem_cpu_s", "continuum_cells", "continuum_wall_s", "continuum_cpu_s"]


def wide_metrics(metrics: pd.DataFrame) -> pd.DataFrame:
    """metrics.csv (one row per scene, model and quantity) as one row per scene and model: each
    quantity's error and DEM noise side by side, then the costs; no column or row left empty
    (a monodisperse scene has no f_L, a model-only scene no error)."""
    metrics = metrics.assign(model=metrics["model"].fillna("")) if "model" in metrics else metrics.assign(model="")
    keys = ["scene", "model"]
    quantities = list(dict.fromkeys(metrics["quantity"]))
    parts = []
    for kind, label in (("error", "error"), ("dem_noise", "DEM noise")):
        if kind in metrics:
            wide = metrics.pivot_table(index=keys, columns="quantity", values=kind, aggfunc="first", sort=False)
            parts.append(wide.reindex(columns=[q for q in quantities if q in wide]).rename(
                columns=lambda q: f"{q} {label}"))
    costs = metrics.groupby(keys, sort=False)[[c for c in COSTS if c in metrics]].first()
    wide = costs.join(parts, how="left") if parts else costs
    order = [c for q in quantities for c in (f"{q} error", f"{q} DEM noise") if c in wide]
    wide = wide[order + [c for c in costs.columns]].dropna(axis=1, how="all").dropna(axis=0, how="all")
    return wide.reset_index()


def validation_section(files: dict, report_dir: Path) -> list:
    """Rheology check, solids-fraction check, calibration, validation table, seed-to-seed DEM
    noise and the DEM box-size study, where this config made or names them."""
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
    if "ycom_summary" in files:
        parts += ["<h2>Every size ratio: species centre of mass against time</h2>",
                  caption(report_dir, "ycom_summary"), image(files["ycom_summary"])]
    if "dem_noise" in files:
        parts += ["<h2>Seed-to-seed DEM noise</h2>", caption(report_dir, "dem_noise"), table(files["dem_noise"])]
    if "box_size_figure" in files:
        parts += ["<h2>DEM box size: what a smaller box costs in accuracy</h2>", caption(report_dir, "dem_box_size"),
                  image(files["box_size_figure"]), table(files["box_size_table"])]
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
             "font-size:12px;display:block;overflow-x:auto}td,th{border:1px solid #ccc;padding:2px 6px}.caption{font-size:13px;color:#333}"
             "</style></head><body><h1>chute-seg validation report</h1>",
             caption(report_dir, "workflow"),
             "<h2>Metrics (all scenes)</h2>", caption(report_dir, "metrics"),
             html_table(wide_metrics(pd.read_csv(metrics_csv))),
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
    out = Path(out)
    temporary = out.with_name(f".{out.name}.tmp")  # never a half-written report
    temporary.write_text("\n".join(parts))
    temporary.replace(out)


if __name__ == "__main__":
    validation_keys = ("rheology_table", "rheology_figure", "calibration", "validation_table", "dem_noise",
                       "solids_fraction_table", "solids_fraction_figure", "ycom_summary", "box_size_table",
                       "box_size_figure")
    main(snakemake.input.metrics, snakemake.input.table, snakemake.input.figure, snakemake.input.figures,
         snakemake.params.report_dir, snakemake.output[0],
         {key: snakemake.input[key] for key in validation_keys if key in snakemake.input.keys()})
