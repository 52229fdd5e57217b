"""One self-contained HTML page: scene list, metrics table, error against run time, and every
figure with its caption (the same captions as `snakemake --report`)."""
import base64
import html
from pathlib import Path

import pandas as pd


def image(path: str) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode()
    return f'<img src="data:image/png;base64,{data}" style="max-width:48%;margin:4px">'


def caption(report_dir: Path, name: str) -> str:
    text = (report_dir / f"{name}.rst").read_text()
    return f"<p class=caption>{html.escape(' '.join(text.split()))}</p>"


def main(metrics_csv, runtime_csv, runtime_png, figures, report_dir, out):
    report_dir = Path(report_dir)
    metrics = pd.read_csv(metrics_csv)
    parts = ["<!doctype html><html><head><meta charset=utf-8><title>chute-seg validation report</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse;"
             "font-size:12px}td,th{border:1px solid #ccc;padding:2px 6px}.caption{font-size:13px;color:#333}"
             "</style></head><body><h1>chute-seg validation report</h1>",
             caption(report_dir, "workflow"),
             "<h2>Metrics (all scenes)</h2>", caption(report_dir, "metrics"),
             metrics.to_html(index=False, float_format=lambda v: f"{v:.4g}", na_rep=""),
             "<h2>Error against run time</h2>", caption(report_dir, "error_vs_runtime"), image(runtime_png),
             pd.read_csv(runtime_csv).to_html(index=False, float_format=lambda v: f"{v:.4g}", na_rep="")]
    by_scene = {}
    for path in figures:
        by_scene.setdefault(Path(path).parent.parent.name, []).append(path)
    for scene, paths in sorted(by_scene.items()):
        parts.append(f"<h2>Scene {html.escape(scene)}</h2>")
        for path in paths:
            parts.append(f"<div>{image(path)}{caption(report_dir, Path(path).stem)}</div>")
    parts.append("</body></html>")
    Path(out).write_text("\n".join(parts))


if __name__ == "__main__":
    main(snakemake.input.metrics, snakemake.input.table, snakemake.input.figure, snakemake.input.figures,
         snakemake.params.report_dir, snakemake.output[0])
