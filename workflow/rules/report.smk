# Report stage: what spans scenes (results/report/, README "Outputs").


rule collect_metrics:
    input:
        metrics=expand(f"{RESULTS}/{{scene}}/comparison/metrics.csv", scene=SCENES),
    output:
        metrics=report(f"{RESULTS}/report/metrics.csv", caption="../report/metrics.rst", category="Report"),
        table=f"{RESULTS}/report/error_vs_runtime.csv",
        figure=report(
            f"{RESULTS}/report/error_vs_runtime.png",
            caption="../report/error_vs_runtime.rst",
            category="Report",
        ),
    log:
        f"{RESULTS}/report/logs/collect_metrics.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/collect_metrics.py"


rule html_report:
    input:
        metrics=rules.collect_metrics.output.metrics,
        table=rules.collect_metrics.output.table,
        figure=rules.collect_metrics.output.figure,
        figures=expand(f"{RESULTS}/{{scene}}/figures/{{figure}}.png", scene=SCENES, figure=FIGURES),
        **validation_outputs(),
    output:
        f"{RESULTS}/report/report.html",
    params:
        report_dir=str(REPO / "workflow/report"),
    log:
        f"{RESULTS}/report/logs/html_report.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/html_report.py"


# The README's default-run numbers and figures (docs/default_run/), from the default config's
# results only: another scene set would overwrite them with numbers of other scenes.
DOCS = REPO / "docs/default_run"
DEFAULT_SCENES = yaml.safe_load((REPO / "workflow/config/default.yaml").read_text())["scenes"]
_mixtures = [n for n in SCENES if SCENES[n]["dem"] and SCENES[n]["continuum"] and not SCENES[n]["monodisperse"]]
_monos = [n for n in SCENES if SCENES[n]["dem"] and SCENES[n]["continuum"] and SCENES[n]["monodisperse"]]
DOCS_FIGURES = {f"{DOCS}/error_vs_runtime.png": f"{RESULTS}/report/error_vs_runtime.png"}
DOCS_FIGURES.update({f"{DOCS}/{name}.png": f"{RESULTS}/{_mixtures[0]}/figures/{name}.png"
                     for name in ("ycom", "f_L_profiles", "v_x_profiles")} if _mixtures else {})
DOCS_FIGURES.update({f"{DOCS}/mono_v_x_profiles.png": f"{RESULTS}/{_monos[0]}/figures/v_x_profiles.png"}
                    if _monos else {})


if config["scenes"] == DEFAULT_SCENES:

    localrules:
        docs,

    rule docs:
        """Target: docs/default_run/ (summary.csv, summary.md, the README's figures) from this run."""
        input:
            metrics=rules.collect_metrics.output.metrics,
            profiles=[f"{RESULTS}/{scene}/{source}/profiles.csv" for scene in SCENES for source in sources_of(scene)],
            figures=list(DOCS_FIGURES.values()),
        output:
            table=f"{DOCS}/summary.csv",
            page=f"{DOCS}/summary.md",
            figures=list(DOCS_FIGURES),
        log:
            f"{RESULTS}/report/logs/docs.log",
        conda:
            "../../envs/continuum.yaml"
        script:
            "../scripts/default_run_docs.py"
