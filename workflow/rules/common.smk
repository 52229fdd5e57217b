# Helpers shared by every stage: the configuration, the scene table and input functions.
import glob
import sys
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

REPO = Path(workflow.basedir)
# The jobs import continuum and lammps_inputs as installed (`pip install -e .`, README);
# parsing the workflow needs only the scene loader, taken from this checkout.
sys.path.insert(0, str(REPO))
from continuum.scene import SceneError, load_scene  # noqa: E402

validate(config, REPO / "workflow/schemas/config.schema.yaml")
RESULTS = config["results"]
SCENE_SCHEMA = REPO / "workflow/schemas/scene.schema.yaml"


def _scene_paths(patterns):
    paths = []
    for pattern in patterns:
        matched = sorted(glob.glob(str(REPO / pattern)))
        if not matched:
            raise WorkflowError(f"config 'scenes': pattern {pattern!r} matches no scene file")
        paths.extend(Path(p) for p in matched)
    return paths


def _load_scenes(patterns):
    """Validate every scene (schema, then ranges) before any job starts."""
    table = {}
    for path in _scene_paths(patterns):
        raw = yaml.safe_load(path.read_text())
        try:
            scene = load_scene(path)  # clearest messages: the field and its allowed range
            validate(raw, SCENE_SCHEMA, set_default=False)
        except (WorkflowError, SceneError) as error:
            raise WorkflowError(f"invalid scene {path}: {error}")
        if scene.name in table:
            raise WorkflowError(
                f"scene name {scene.name!r} is used by both {table[scene.name]['path']} and {path}"
            )
        table[scene.name] = {
            "path": str(path),
            "size_ratio": scene.size_ratio,
            "dem": scene.dem is not None,
            "continuum": scene.continuum is not None,
            "monodisperse": scene.monodisperse,
        }
        if not (table[scene.name]["dem"] or table[scene.name]["continuum"]):
            raise WorkflowError(f"scene {scene.name!r}: has neither 'dem' nor 'continuum'; nothing to run")
    return table


SCENES = _load_scenes(config["scenes"])
DEM_SCENES = [name for name, s in SCENES.items() if s["dem"]]
CONTINUUM_SCENES = [name for name, s in SCENES.items() if s["continuum"]]
# One-way coupling (velocity from DEM) only where there is DEM and a segregation equation.
ONE_WAY_SCENES = [
    name
    for name in CONTINUUM_SCENES
    if config["one_way"] and SCENES[name]["dem"] and not SCENES[name]["monodisperse"]
]
RHEOLOGY_SCENES = sorted(_load_scenes(config["rheology"])) if config["rheology"] else []
if set(RHEOLOGY_SCENES) - set(DEM_SCENES):
    raise WorkflowError(
        f"config 'rheology': scenes {sorted(set(RHEOLOGY_SCENES) - set(DEM_SCENES))} must also be "
        "in 'scenes' and have a 'dem' section"
    )
CALIBRATION = config.get("calibration")
TRAINING_SCENES = CALIBRATION["training"] if CALIBRATION else []
for name in TRAINING_SCENES:
    if name not in SCENES or not (SCENES[name]["dem"] and SCENES[name]["continuum"]):
        raise WorkflowError(
            f"config 'calibration.training': {name!r} must be a scene of this run with dem and continuum"
        )


def scene_role(name):
    if SCENES[name]["monodisperse"]:
        return "check"
    return "training" if name in TRAINING_SCENES else "held_back"


def calibration_inputs(wildcards):
    files = {
        "scenes": [SCENES[name]["path"] for name in TRAINING_SCENES],
        "dem_profiles": [f"{RESULTS}/{name}/dem/profiles.csv" for name in TRAINING_SCENES],
        "dem_timeseries": [f"{RESULTS}/{name}/dem/timeseries.csv" for name in TRAINING_SCENES],
        "dem_runs": [f"{RESULTS}/{name}/dem/run.json" for name in TRAINING_SCENES],
    }
    if RHEOLOGY_SCENES and CALIBRATION.get("measured_a", True):
        files["rheology"] = f"{RESULTS}/validation/rheology_fit.csv"
    return files


FIGURES = ["f_L_profiles", "v_x_profiles", "ycom", "v_avg", "I_tau_profiles"]


def _alternatives(names):
    return "|".join(sorted(names)) if names else "(?!x)x"


wildcard_constraints:
    scene=_alternatives(SCENES),


def scene_file(wildcards):
    return SCENES[wildcards.scene]["path"]


def scene_dir(wildcards):
    return f"{RESULTS}/{wildcards.scene}"


def sources_of(scene):
    """The model outputs a scene has: some of dem, continuum, continuum_oneway."""
    sources = []
    if SCENES[scene]["dem"]:
        sources.append("dem")
    if SCENES[scene]["continuum"]:
        sources.append("continuum")
    if scene in ONE_WAY_SCENES:
        sources.append("continuum_oneway")
    return sources


def comparison_inputs(wildcards):
    """Contract files and run records of every source of a scene, by name."""
    files = {}
    for source in sources_of(wildcards.scene):
        parts = ("profiles.csv", "timeseries.csv", "run.json") + (("scene.yaml",) if source != "dem" else ())
        for part in parts:
            files[f"{source}_{part.split('.')[0]}"] = f"{RESULTS}/{wildcards.scene}/{source}/{part}"
    for source in sources_of(wildcards.scene):
        files[f"{source}_benchmark"] = f"{RESULTS}/{wildcards.scene}/benchmarks/{source}_run.tsv"
    return files


def continuum_scene_inputs(wildcards):
    """DEM files the continuum scene is prepared from (none for a continuum-only scene), and
    the calibrated closure constants where the config calibrates."""
    files = {}
    if CALIBRATION:
        files["calibration"] = f"{RESULTS}/validation/calibration.yaml"
    if SCENES[wildcards.scene]["dem"]:
        files["dem_profiles"] = f"{RESULTS}/{wildcards.scene}/dem/profiles.csv"
        files["dem_run"] = f"{RESULTS}/{wildcards.scene}/dem/run.json"
    return files


def final_outputs():
    per_scene = expand(f"{RESULTS}/{{scene}}/comparison/metrics.csv", scene=SCENES)
    per_scene += expand(f"{RESULTS}/{{scene}}/figures/{{figure}}.png", scene=SCENES, figure=FIGURES)
    spanning = [
        f"{RESULTS}/report/metrics.csv",
        f"{RESULTS}/report/error_vs_runtime.csv",
        f"{RESULTS}/report/error_vs_runtime.png",
        f"{RESULTS}/report/report.html",
    ]
    if RHEOLOGY_SCENES:
        spanning += [f"{RESULTS}/validation/rheology_fit.csv", f"{RESULTS}/validation/rheology_fit.png"]
    if CALIBRATION:
        spanning += [f"{RESULTS}/validation/calibration.yaml", f"{RESULTS}/validation/validation_metrics.csv"]
    return per_scene + spanning
