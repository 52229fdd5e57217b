# chute-seg: DEM + continuum validation of size segregation in a periodic chute.
#
#   snakemake --cores 2                                   # small embedded default set
#   snakemake --cores 2 --configfile workflow/config/ci.yaml
#   snakemake --cores 2 --configfile workflow/config/paper_reduced.yaml
#
# Stages, one file each in workflow/rules/: dem (generate -> run -> bin),
# continuum (prepare scene from DEM -> solve, two-way and one-way),
# compare (per-scene metrics and figures), report (all scenes), sweep (model-only what-if grids).

from snakemake.utils import min_version

min_version("9.0")


configfile: f"{workflow.basedir}/workflow/config/default.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/dem.smk"
include: "workflow/rules/continuum.smk"
include: "workflow/rules/compare.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/validation.smk"
include: "workflow/rules/sweep.smk"


rule all:
    input:
        final_outputs(),
        SWEEP_OUTPUTS,
    default_target: True
