"""Every shipped scene is valid, and the paper scenes are exactly what their generator writes."""
import importlib.util

import pytest
import yaml
from snakemake.utils import validate

from chute_core.scene import load_scene
from tests.helpers import REPO

SCENE_FILES = sorted((REPO / "workflow/scenes").rglob("*.yaml"))
SCHEMA = REPO / "workflow/schemas/scene.schema.yaml"


def generator():
    spec = importlib.util.spec_from_file_location("make_paper_scenes", REPO / "workflow/scripts/make_paper_scenes.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("path", SCENE_FILES, ids=lambda p: str(p.relative_to(REPO / "workflow/scenes")))
def test_scene_is_valid(path):
    validate(yaml.safe_load(path.read_text()), SCHEMA, set_default=False)
    scene = load_scene(path)
    assert path.stem == scene.name, "file name and scene name must agree (names are used in paths)"


def test_paper_scenes_match_generator():
    module = generator()
    written = dict(module.all_scenes())
    on_disk = set((REPO / "workflow/scenes/paper").rglob("*.yaml"))
    assert on_disk == set(written), "paper scene files differ from make_paper_scenes.py: rerun it"
    for path, data in written.items():
        assert path.read_text() == module.render(data), f"{path} was edited by hand; edit the generator"


def test_paper_forms_share_the_physics():
    """Full, reduced and tiny forms of a case differ only in size and duration."""
    module = generator()
    physics = ("size_ratio", "f_large", "angle_deg", "initial")
    by_case = {}
    for _, data in module.all_scenes():
        by_case.setdefault(tuple(data[k] for k in physics), []).append(data)
    assert len(by_case) == 15
    assert all(len(forms) == 3 for forms in by_case.values())
    assert {c[0] for c in by_case} == {1.25, 1.5, 2.0, 2.5, 3.0}
