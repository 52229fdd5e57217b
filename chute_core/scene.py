"""Scene: one case of the chute problem, read from YAML or a dict and validated.

A scene is the public interface shared by the continuum solver, the DEM runner
and the pipeline (see SPEC "Scene files"). The fixed keys are

    name          unique identifier, used in paths          [A-Za-z0-9._-]+
    size_ratio    r = d_L / d_S                              1 <= r <= 10 (1: monodisperse)
    f_large       f_L^T, large volume among all solids       0 <= f_L^T <= 1
    angle_deg     chute inclination theta, degrees           0 < theta < 90
    layer_height  settled layer height h, small diameters    h > 0
    initial       lnb | snb | mixed | list/str of L,S layers (bottom first)
                  | {sigmoid: {...}} | {profile_csv: PATH}
    t_end         end time, (d/g)^1/2                         t_end > 0
    output_every  output interval                            0 < dt_out <= t_end
    params        overrides of closure parameters (optional; checked by the model)
    continuum     present: run the model on this scene (mapping of numerics)
    dem           present: run DEM on this scene (mapping of DEM settings)

Every check runs before any expensive work and raises SceneError naming the
field and the allowed range. Other keys are kept and passed through.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import yaml

ARRANGEMENTS = ("lnb", "snb", "mixed")
NAME_PATTERN = re.compile(r"^[A-Za-z0-9._-]+$")
MAX_SIZE_RATIO = 10.0


class SceneError(ValueError):
    """An invalid scene; the message names the scene, the field and the allowed range."""


@dataclass(frozen=True)
class Initial:
    """Initial arrangement of the species.

    kind: "lnb", "snb", "mixed", "layers" (layers holds "L"/"S" bottom first),
    "sigmoid" (sigmoid holds y0, width, f_bottom, f_top:
    f_L(y) = f_bottom + (f_top - f_bottom) / (1 + exp(-(y - y0) / width))),
    or "profile_csv" (path of a CSV with columns y, f_L).
    """

    kind: str
    layers: tuple[str, ...] = ()
    sigmoid: Mapping[str, float] | None = None
    profile_csv: Path | None = None

    def as_layers(self) -> tuple[str, ...]:
        """The arrangement as a layer list where it is one (lnb = LS, snb = SL)."""
        return {"lnb": ("L", "S"), "snb": ("S", "L")}.get(self.kind, self.layers)


@dataclass(frozen=True)
class Scene:
    name: str
    size_ratio: float
    f_large: float
    angle_deg: float
    layer_height: float
    initial: Initial
    t_end: float
    output_every: float
    params: Mapping[str, Any] = field(default_factory=dict)
    continuum: Mapping[str, Any] | None = None
    dem: Mapping[str, Any] | None = None
    extra: Mapping[str, Any] = field(default_factory=dict)
    source: Path | None = None

    @property
    def theta(self) -> float:
        """Inclination in radians."""
        return math.radians(self.angle_deg)

    @property
    def monodisperse(self) -> bool:
        """True where no segregation equation is needed: r = 1 or f_L^T in {0, 1}."""
        return self.size_ratio == 1.0 or self.f_large in (0.0, 1.0)


def _fail(scene_name: str, field_name: str, message: str) -> SceneError:
    return SceneError(f"scene '{scene_name}': field '{field_name}' {message}")


def _number(raw: Mapping[str, Any], scene_name: str, key: str, low: float, high: float,
            low_open: bool, high_open: bool, allowed: str) -> float:
    if key not in raw:
        raise _fail(scene_name, key, f"is missing (allowed: {allowed})")
    value = raw[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _fail(scene_name, key, f"must be a number, got {value!r} (allowed: {allowed})")
    value = float(value)
    below = value <= low if low_open else value < low
    above = value >= high if high_open else value > high
    if not math.isfinite(value) or below or above:
        raise _fail(scene_name, key, f"= {value!r} is out of range (allowed: {allowed})")
    return value


def _initial(value: Any, scene_name: str, base_dir: Path | None) -> Initial:
    allowed = ("lnb | snb | mixed | a list or string of L/S layers, bottom first (e.g. [L, S, L, S] "
               "or LSLS) | {sigmoid: {y0, width, f_bottom, f_top}} | {profile_csv: PATH}")
    if isinstance(value, str) and value.lower() in ARRANGEMENTS:
        return Initial(kind=value.lower())
    if isinstance(value, str) and value and set(value.upper()) <= {"L", "S"}:
        value = list(value.upper())
    if isinstance(value, (list, tuple)):
        layers = tuple(str(v).upper() for v in value)
        if len(layers) < 2 or not set(layers) <= {"L", "S"}:
            raise _fail(scene_name, "initial", f"= {value!r}: a layer list needs two or more entries "
                        f"of L or S (allowed: {allowed})")
        return Initial(kind="layers", layers=layers)
    if isinstance(value, Mapping) and set(value) == {"sigmoid"}:
        sig = value["sigmoid"]
        keys = {"y0", "width", "f_bottom", "f_top"}
        if not isinstance(sig, Mapping) or set(sig) != keys:
            raise _fail(scene_name, "initial.sigmoid", f"needs exactly the keys {sorted(keys)}")
        sig = {k: float(v) for k, v in sig.items()}
        if not sig["width"] > 0:
            raise _fail(scene_name, "initial.sigmoid.width", f"= {sig['width']} must be > 0")
        for k in ("f_bottom", "f_top"):
            if not 0.0 <= sig[k] <= 1.0:
                raise _fail(scene_name, f"initial.sigmoid.{k}", f"= {sig[k]} must be in [0, 1]")
        return Initial(kind="sigmoid", sigmoid=sig)
    if isinstance(value, Mapping) and set(value) == {"profile_csv"}:
        path = Path(str(value["profile_csv"]))
        if not path.is_absolute() and base_dir is not None and not path.exists():
            path = base_dir / path
        if not path.is_file():
            raise _fail(scene_name, "initial.profile_csv", f"= {str(path)!r}: no such file")
        return Initial(kind="profile_csv", profile_csv=path)
    raise _fail(scene_name, "initial", f"= {value!r} is not a known arrangement (allowed: {allowed})")


def _section(raw: Mapping[str, Any], scene_name: str, key: str) -> Mapping[str, Any] | None:
    if key not in raw:
        return None
    value = raw[key]
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise _fail(scene_name, key, f"must be a mapping, got {value!r}")
    return dict(value)


FIXED_KEYS = ("name", "size_ratio", "f_large", "angle_deg", "layer_height", "initial", "t_end",
              "output_every", "params", "continuum", "dem")


def load_scene(source: str | Path | Mapping[str, Any]) -> Scene:
    """Read and validate a scene from a YAML path or a mapping with the same keys."""
    base_dir = None
    path = None
    if isinstance(source, Mapping):
        raw = dict(source)
    else:
        path = Path(source)
        if not path.is_file():
            raise SceneError(f"scene file {str(path)!r} does not exist")
        raw = yaml.safe_load(path.read_text())
        base_dir = path.parent
        if not isinstance(raw, Mapping):
            raise SceneError(f"scene file {str(path)!r} must hold a mapping of scene keys")

    name = raw.get("name")
    if not isinstance(name, str) or not NAME_PATTERN.match(name):
        raise _fail(str(name), "name", f"= {name!r} must be a non-empty string of letters, digits, "
                    "'.', '_' or '-' (it is used in paths)")
    size_ratio = _number(raw, name, "size_ratio", 1.0, MAX_SIZE_RATIO, False, False,
                         f"1 <= size_ratio <= {MAX_SIZE_RATIO:g}; d_L / d_S, 1 means monodisperse")
    f_large = _number(raw, name, "f_large", 0.0, 1.0, False, False, "0 <= f_large <= 1")
    angle = _number(raw, name, "angle_deg", 0.0, 90.0, True, True, "0 < angle_deg < 90")
    height = _number(raw, name, "layer_height", 0.0, math.inf, True, True,
                     "layer_height > 0, in small diameters")
    t_end = _number(raw, name, "t_end", 0.0, math.inf, True, True, "t_end > 0")
    output_every = _number(raw, name, "output_every", 0.0, t_end, True, False,
                           f"0 < output_every <= t_end = {t_end:g}")
    if "initial" not in raw:
        raise _fail(name, "initial", "is missing (allowed: lnb | snb | mixed | layer list | sigmoid | profile_csv)")
    initial = _initial(raw["initial"], name, base_dir)
    params = _section(raw, name, "params") or {}
    return Scene(
        name=name, size_ratio=size_ratio, f_large=f_large, angle_deg=angle, layer_height=height,
        initial=initial, t_end=t_end, output_every=output_every, params=params,
        continuum=_section(raw, name, "continuum"), dem=_section(raw, name, "dem"),
        extra={k: v for k, v in raw.items() if k not in FIXED_KEYS}, source=path,
    )
