# Helpers shared by every stage: the configuration, the scene table and input functions.
import glob
import json
import sys
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

REPO = Path(workflow.basedir)
# The jobs import continuum and lammps_inputs as installed (`pip install -e .`, README);
# parsing the workflow needs only the scene loader, taken from this checkout.
sys.path.insert(0, str(REPO))
from continuum.parameters import parameters_for  # noqa: E402
from chute_core.scene import SceneError, load_scene  # noqa: E402

validate(config, REPO / "workflow/schemas/config.schema.yaml")
RESULTS = config["results"]
SCENE_SCHEMA = REPO / "workflow/schemas/scene.schema.yaml"


# What a DEM run depends on: an archived run counts only while these are unchanged.
DEM_KEYS = ("size_ratio", "f_large", "angle_deg", "layer_height", "initial", "t_end", "output_every", "dem")
DEM_PARTS = ("profiles.csv", "timeseries.csv", "run.json")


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
            if scene.continuum is not None:
                # closure parameters too (e.g. g(f_L) beyond its table), before any DEM runs
                parameters_for(scene, warn=lambda message: None)
        except (WorkflowError, SceneError) as error:
            raise WorkflowError(f"invalid scene {path}: {error}")
        if scene.name in table:
            raise WorkflowError(
                f"scene name {scene.name!r} is used by both {table[scene.name]['path']} and {path}"
            )
        table[scene.name] = {
            "path": str(path),
            "dem_definition": {k: raw.get(k) for k in DEM_KEYS},
            "size_ratio": scene.size_ratio,
            "dem": scene.dem is not None,
            "diffusion": (scene.dem or {}).get("diffusion_from") is not None,
            "continuum": scene.continuum is not None,
            "monodisperse": scene.monodisperse,
        }
        if not (table[scene.name]["dem"] or table[scene.name]["continuum"]):
            raise WorkflowError(f"scene {scene.name!r}: has neither 'dem' nor 'continuum'; nothing to run")
    return table


SCENES = _load_scenes(config["scenes"])


def _without_seed(definition):
    """A scene's DEM definition but for its seed: what a replica shares with its reference."""
    return {**definition, "dem": {k: v for k, v in definition["dem"].items() if k != "seed"}}


def _replicas(replicas, scenes):
    """Config 'replicas' (replica -> reference), checked against every scene of the config
    (before dem_archive_only leaves any out): both DEM scenes, the same definition but for
    another DEM seed, no replica of a replica."""
    for replica, reference in replicas.items():
        for role, name in (("replica", replica), ("reference", reference)):
            if name not in scenes or not scenes[name]["dem"]:
                raise WorkflowError(f"config 'replicas': {role} {name!r} must be a scene of this config with "
                                    f"a 'dem' section (scenes: {', '.join(sorted(scenes))})")
        if reference in replicas or replica == reference:
            raise WorkflowError(f"config 'replicas': reference {reference!r} of {replica!r} must be a scene "
                                "that is not itself a replica")
        unseeded = [_without_seed(scenes[name]["dem_definition"]) for name in (replica, reference)]
        differ = sorted(k for k in unseeded[0] if unseeded[0][k] != unseeded[1][k])
        if differ:
            raise WorkflowError(f"config 'replicas': {replica!r} must be {reference!r} with another DEM seed "
                                f"only; it differs in {', '.join(differ)}")
        if scenes[replica]["dem_definition"] == scenes[reference]["dem_definition"]:
            raise WorkflowError(f"config 'replicas': {replica!r} has the dem.seed of {reference!r}; the same seed "
                                "repeats the run exactly and measures no noise")
    return dict(replicas)


REPLICAS = _replicas(config["replicas"], SCENES)


def _archive_folder(path):
    """The archive as targets name it: relative to the working directory when inside it."""
    folder = (REPO / path).resolve()
    return str(folder.relative_to(Path.cwd())) if folder.is_relative_to(Path.cwd()) else str(folder)


ARCHIVE = _archive_folder(config["dem_archive"]) if config.get("dem_archive") else None


def _archived(name):
    """A complete DEM run of exactly this scene, committed under the archive folder."""
    if not ARCHIVE or not SCENES[name]["dem"]:
        return False
    folder = Path(ARCHIVE) / name
    try:
        same = yaml.safe_load((folder / "scene.yaml").read_text()) == SCENES[name]["dem_definition"]
        complete = json.loads((folder / "run.json").read_text()).get("status") == "complete"
    except (OSError, ValueError):
        return False
    if not same:
        print(f"chute-seg: archived DEM of {name!r} is of an older scene definition; DEM will rerun",
              file=sys.stderr)
    return same and complete


ARCHIVED = [name for name in SCENES if _archived(name)]
if config["dem_archive_only"]:
    # Report what the archive holds: DEM scenes without an archived run are left out, loudly.
    unarchived = [name for name, s in SCENES.items() if s["dem"] and name not in ARCHIVED]
    if unarchived:
        print(f"chute-seg: dem_archive_only: leaving out {len(unarchived)} scene(s) without an archived "
              f"DEM run: {', '.join(unarchived)}", file=sys.stderr)
    SCENES = {name: s for name, s in SCENES.items() if name not in unarchived}
DEM_SCENES = [name for name, s in SCENES.items() if s["dem"]]
# DEM scenes that also make diffusion.csv (dem.diffusion_from): their binning and archive rules add it.
DIFFUSION_SCENES = [name for name in DEM_SCENES if SCENES[name]["diffusion"]]
CONTINUUM_SCENES = [name for name, s in SCENES.items() if s["continuum"]]
# One-way coupling (velocity from DEM) only where there is DEM and a segregation equation.
ONE_WAY_SCENES = [
    name
    for name in CONTINUUM_SCENES
    if config["one_way"] and SCENES[name]["dem"] and not SCENES[name]["monodisperse"]
]
RHEOLOGY_SCENES = sorted(set(_load_scenes(config["rheology"])) & set(SCENES)) if config["rheology"] else []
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


if set(TRAINING_SCENES) & set(REPLICAS):
    raise WorkflowError(f"config 'calibration.training': {sorted(set(TRAINING_SCENES) & set(REPLICAS))} are "
                        "replicas (config 'replicas'): a replica measures DEM noise and is never fitted on")


def scene_role(name):
    """replica: another DEM seed of a reference scene (measures the DEM noise, never fitted
    on, never counted towards the goal); check: monodisperse; training: the closures were
    fitted on it; held_back: a mixture never used in any fit."""
    if name in REPLICAS:
        return "replica"
    if SCENES[name]["monodisperse"]:
        return "check"
    return "training" if name in TRAINING_SCENES else "held_back"


def calibration_inputs(wildcards):
    files = {
        "scenes": [SCENES[name]["path"] for name in TRAINING_SCENES],
        "dem_profiles": [dem_file(name, "profiles.csv") for name in TRAINING_SCENES],
        "dem_timeseries": [dem_file(name, "timeseries.csv") for name in TRAINING_SCENES],
        "dem_runs": [dem_file(name, "run.json") for name in TRAINING_SCENES],
    }
    if frozen_closure_names():
        files["rheology"] = f"{RESULTS}/validation/rheology_fit.csv"
    return files


def frozen_closure_names():
    """Closure constants the calibration freezes at their DEM-measured values (needs rheology)."""
    if not RHEOLOGY_SCENES:
        return []
    return [name for name in ("a", "b") if CALIBRATION.get(f"measured_{name}", True)]


TO_ARCHIVE = [name for name in DEM_SCENES if ARCHIVE and name not in ARCHIVED]


def dem_file(scene, part):
    """A DEM output of a scene (part: profiles.csv, timeseries.csv, run.json, diffusion.csv
    where the scene has dem.diffusion_from, or benchmark):
    from the archive where the scene's run is archived, else from this run's results."""
    if scene in ARCHIVED:
        return f"{ARCHIVE}/{scene}/" + ("dem_run.tsv" if part == "benchmark" else part)
    if part == "benchmark":
        return f"{RESULTS}/{scene}/benchmarks/dem_run.tsv"
    return f"{RESULTS}/{scene}/dem/{part}"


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
        if source == "dem":
            for part in DEM_PARTS + ("benchmark",):
                files[f"dem_{part.split('.')[0]}"] = dem_file(wildcards.scene, part)
            continue
        for part in ("profiles.csv", "timeseries.csv", "run.json", "scene.yaml"):
            files[f"{source}_{part.split('.')[0]}"] = f"{RESULTS}/{wildcards.scene}/{source}/{part}"
        files[f"{source}_benchmark"] = f"{RESULTS}/{wildcards.scene}/benchmarks/{source}_run.tsv"
    return files


def continuum_scene_inputs(wildcards):
    """DEM files the continuum scene is prepared from (none for a continuum-only scene), and
    the calibrated closure constants where the config calibrates."""
    files = {}
    if CALIBRATION:
        files["calibration"] = f"{RESULTS}/validation/calibration.yaml"
    if SCENES[wildcards.scene]["dem"]:
        files["dem_profiles"] = dem_file(wildcards.scene, "profiles.csv")
        files["dem_run"] = dem_file(wildcards.scene, "run.json")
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
    return per_scene + spanning + list(validation_outputs().values())


# Replica pairs whose two DEM runs are both in this run (dem_archive_only may leave one out).
SEED_PAIRS = {replica: reference for replica, reference in REPLICAS.items()
              if replica in DEM_SCENES and reference in DEM_SCENES}
MIXTURE_DEM_SCENES = [name for name in DEM_SCENES if not SCENES[name]["monodisperse"]]


def unmeasured_pairs():
    """Replica pairs left out of the seed noise, each with its reference and the reason."""
    return {replica: (reference, f"DEM of {', '.join(n for n in (replica, reference) if n not in DEM_SCENES)} "
                                 "not in this run (dem_archive_only: no archived run)")
            for replica, reference in REPLICAS.items() if replica not in SEED_PAIRS}


def seed_pair_inputs(wildcards):
    """Both DEM runs of every measured replica pair, in SEED_PAIRS order."""
    return {
        "reference_profiles": [dem_file(ref, "profiles.csv") for ref in SEED_PAIRS.values()],
        "reference_timeseries": [dem_file(ref, "timeseries.csv") for ref in SEED_PAIRS.values()],
        "replica_profiles": [dem_file(rep, "profiles.csv") for rep in SEED_PAIRS],
        "replica_timeseries": [dem_file(rep, "timeseries.csv") for rep in SEED_PAIRS],
    }


def replica_series_input(wildcards):
    """A reference scene's replica DEM ycom(t), for its ycom figure (none for other scenes)."""
    return {"replica_timeseries": [dem_file(rep, "timeseries.csv")
                                   for rep, ref in SEED_PAIRS.items() if ref == wildcards.scene]}


def validation_outputs():
    """What the validation stage makes under this config, by name."""
    files = {}
    if RHEOLOGY_SCENES:
        files["rheology_table"] = f"{RESULTS}/validation/rheology_fit.csv"
        files["rheology_figure"] = f"{RESULTS}/validation/rheology_fit.png"
    if CALIBRATION:
        files["calibration"] = f"{RESULTS}/validation/calibration.yaml"
        files["validation_table"] = f"{RESULTS}/validation/validation_metrics.csv"
    if REPLICAS:
        files["dem_noise"] = f"{RESULTS}/validation/dem_noise.csv"
    if RHEOLOGY_SCENES and MIXTURE_DEM_SCENES:
        files["solids_fraction_table"] = f"{RESULTS}/validation/solids_fraction_check.csv"
        files["solids_fraction_figure"] = f"{RESULTS}/validation/solids_fraction_check.png"
    return files
