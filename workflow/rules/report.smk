# Report stage: what spans scenes (SPEC layout results/report/).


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
