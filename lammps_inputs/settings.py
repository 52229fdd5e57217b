"""DEM settings: the scene's `dem:` mapping, validated, with the contact physics it implies.

Every field is checked before any geometry is built or LAMMPS is started; an
invalid value raises SceneError naming the scene, the field `dem.<key>` and the
allowed range (the same style as chute_core.scene).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Mapping

from chute_core.scene import Scene, SceneError
from chute_core.species import species_diameters

CONTACT_MODELS = ("granular", "hooke_history")
# Neighbour-list styles: `multi` bins each species by its own cutoff, faster where r is large
# (an r = 3 chute ran 1.17x faster than with `bin` on this project's machine).
NEIGHBOR_STYLES = ("bin", "multi")
# Sampling interval of the binning fixes: 20 samples per 2-time-unit window, as the paper averages.
SAMPLE_INTERVAL = 0.1
AVERAGING_WINDOW = 2.0
STEPS_PER_CONTACT = 25
# Vertical diffusion (dem.diffusion_from): sphere heights every DIFFUSION_INTERVAL (whole
# sampling intervals, so whole steps), mean-square displacements over these lags (time units).
DIFFUSION_INTERVAL = 0.5
DIFFUSION_LAGS = (1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0)  # 64: a strain of 4 at gammadot 0.06 (21 deg)


@dataclass(frozen=True)
class DemSettings:
    box: tuple[float, float]
    seed: int
    contact: str
    kn: float
    kt_ratio: float
    friction: float
    restitution: float
    tangential_damping: float
    dt: float
    t_settle: float | None
    restart_every: float
    snapshots_every: float | None
    bin_width: float
    packing_fraction: float
    base_jitter: float
    min_flow_velocity: float
    flow_check_time: float
    thermo_every: float
    diagnostics: bool
    size_spread: float
    diffusion_from: float | None
    neighbor: str = "bin"

    def as_record(self) -> dict[str, Any]:
        return asdict(self)


def contact_time(kn: float, restitution: float, reduced_mass: float) -> float:
    """Duration of a linear spring-dashpot collision with restitution e and reduced mass m_eff."""
    return math.sqrt(math.pi ** 2 + math.log(restitution) ** 2) * math.sqrt(reduced_mass / kn)


def hooke_damping(kn: float, restitution: float, reduced_mass: float) -> float:
    """gamma_n (1/time) of gran/hooke/history giving restitution e for a pair of reduced mass m_eff.

    One gamma_n serves every pair, so e holds only for this m_eff; heavier pairs are more damped.
    """
    ln_e = math.log(restitution)
    return -2.0 * ln_e * math.sqrt(kn / reduced_mass) / math.sqrt(math.pi ** 2 + ln_e ** 2)


def restitution_of_pair(kn: float, gamma_n: float, reduced_mass: float) -> float:
    """Restitution a gran/hooke/history pair of reduced mass m_eff gets from one gamma_n."""
    omega_sq = kn / reduced_mass - gamma_n ** 2 / 4.0
    return math.exp(-gamma_n * math.pi / (2.0 * math.sqrt(omega_sq)))


def default_size_spread(scene: Scene) -> float:
    """A single-species layer gets a +-10% uniform diameter spread: equal spheres in a small
    periodic box crystallise and then slide (seen here: 6 d box, 25 deg, ordered at t ~ 160,
    v_avg doubled). Two species of r >= 1.25 do not, and keep their exact sizes."""
    return 0.1 if len(species_diameters(scene)) == 1 else 0.0


def lightest_reduced_mass(scene: Scene, size_spread: float) -> float:
    """Reduced mass of the shortest contact: two of the smallest spheres of the smallest species."""
    d_min = min(species_diameters(scene).values()) * (1.0 - size_spread)
    return d_min ** 3 / 2.0  # m = d^3 with rho_p = 6/pi


def _fail(scene: Scene, key: str, message: str) -> SceneError:
    return SceneError(f"scene '{scene.name}': field 'dem.{key}' {message}")


def _number(scene: Scene, raw: Mapping[str, Any], key: str, default: float | None,
            ok, allowed: str) -> float | None:
    value = raw.get(key, default)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _fail(scene, key, f"must be a number, got {value!r} (allowed: {allowed})")
    if not ok(float(value)):
        raise _fail(scene, key, f"= {value!r} is out of range (allowed: {allowed})")
    return float(value)


def _is_multiple(value: float, unit: float) -> bool:
    ratio = value / unit
    return abs(ratio - round(ratio)) < 1e-6 * max(1.0, ratio) and round(ratio) >= 1


def default_t_settle(fall_height: float) -> float:
    """Free-fall time from the top lattice plane, three times over, plus 10 to come to rest."""
    return math.ceil(10.0 + 3.0 * math.sqrt(2.0 * fall_height))


def load_dem_settings(scene: Scene) -> DemSettings:
    """Validate scene.dem (a mapping, possibly empty) into DemSettings; raises SceneError."""
    if scene.dem is None:
        raise SceneError(f"scene '{scene.name}': field 'dem' is missing, so the scene asks for no DEM run")
    raw = dict(scene.dem)
    known = set(DemSettings.__dataclass_fields__)
    unknown = sorted(set(raw) - known)
    if unknown:
        raise _fail(scene, unknown[0], f"is not a DEM setting (allowed keys: {', '.join(sorted(known))})")
    d_max = max(species_diameters(scene).values())

    box = raw.get("box", [20, 20])
    if (not isinstance(box, (list, tuple)) or len(box) != 2
            or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in box)):
        raise _fail(scene, "box", f"= {box!r} must be [Lx, Ly], two numbers in small diameters")
    if min(box) < 2.0 * d_max:  # smaller, a sphere would touch its own periodic image's neighbours
        raise _fail(scene, "box", f"= {list(box)!r} is out of range (allowed: Lx, Ly >= 2 d_L = {2 * d_max:g})")

    seed = raw.get("seed", 12345)
    if isinstance(seed, bool) or not isinstance(seed, int) or not 1 <= seed < 2 ** 31:
        raise _fail(scene, "seed", f"= {seed!r} is out of range (allowed: integer 1 <= seed < 2^31)")
    contact = raw.get("contact", "granular")
    if contact not in CONTACT_MODELS:
        raise _fail(scene, "contact", f"= {contact!r} is not known (allowed: {' | '.join(CONTACT_MODELS)})")
    neighbor = raw.get("neighbor", "bin")
    if neighbor not in NEIGHBOR_STYLES:
        raise _fail(scene, "neighbor", f"= {neighbor!r} is not known (allowed: {' | '.join(NEIGHBOR_STYLES)})")
    diagnostics = raw.get("diagnostics", True)
    if not isinstance(diagnostics, bool):
        raise _fail(scene, "diagnostics", f"= {diagnostics!r} must be true or false")

    kn = _number(scene, raw, "kn", 2e5, lambda v: v > 0, "kn > 0, in m g / d")
    kt_ratio = _number(scene, raw, "kt_ratio", 2.0 / 7.0, lambda v: 0 < v <= 1, "0 < kt_ratio <= 1")
    friction = _number(scene, raw, "friction", 0.5, lambda v: v >= 0, "friction >= 0")
    restitution = _number(scene, raw, "restitution", 0.88, lambda v: 0 < v < 1, "0 < restitution < 1")
    tangential_damping = _number(scene, raw, "tangential_damping", 0.5, lambda v: 0 <= v <= 1,
                                 "0 <= tangential_damping <= 1, as a fraction of the normal damping")
    size_spread = _number(scene, raw, "size_spread", default_size_spread(scene), lambda v: 0 <= v <= 0.3,
                          "0 <= size_spread <= 0.3: diameters uniform in d (1 -+ size_spread)")
    t_c = contact_time(kn, restitution, lightest_reduced_mass(scene, size_spread))
    auto_dt = SAMPLE_INTERVAL / math.ceil(SAMPLE_INTERVAL / (t_c / STEPS_PER_CONTACT))
    dt = _number(scene, raw, "dt", auto_dt, lambda v: 0 < v <= t_c / 10,
                 f"0 < dt <= t_c / 10 = {t_c / 10:.3g} (contact time t_c = {t_c:.3g})")
    if not _is_multiple(SAMPLE_INTERVAL, dt):
        raise _fail(scene, "dt", f"= {dt!r}: {SAMPLE_INTERVAL} / dt must be an integer (sampling interval)")

    window = min(AVERAGING_WINDOW, scene.output_every)
    if not _is_multiple(scene.output_every, SAMPLE_INTERVAL):
        raise SceneError(f"scene '{scene.name}': field 'output_every' = {scene.output_every!r} must be a "
                         f"multiple of the DEM sampling interval {SAMPLE_INTERVAL}")
    if not _is_multiple(window, SAMPLE_INTERVAL):
        raise SceneError(f"scene '{scene.name}': field 'output_every' gives an averaging window {window} "
                         f"that is not a multiple of {SAMPLE_INTERVAL}")
    t_settle = _number(scene, raw, "t_settle", None, lambda v: v > 0, "t_settle > 0 (default: from the fall height)")
    default_restart = min(scene.t_end, scene.output_every * math.ceil(20.0 / scene.output_every))
    restart_every = _number(scene, raw, "restart_every", default_restart,
                            lambda v: _is_multiple(v, scene.output_every),
                            f"a positive multiple of output_every = {scene.output_every:g}")
    snapshots_every = _number(scene, raw, "snapshots_every", None, lambda v: _is_multiple(v, dt),
                              "a positive multiple of dt (dumps are written only when this is set)")
    bin_width = _number(scene, raw, "bin_width", 0.5, lambda v: 0 < v <= scene.layer_height / 4,
                        f"0 < bin_width <= layer_height / 4 = {scene.layer_height / 4:g}")
    # 0.56: solid volume per area over the free-surface height measured at t = 2 here
    # (0.546 to 0.566 over four scenes, r = 1 to 2, 8 d to 16 d layers)
    packing_fraction = _number(scene, raw, "packing_fraction", 0.56, lambda v: 0.3 <= v <= 0.74,
                               "0.3 <= packing_fraction <= 0.74 (settled volume fraction used to size the layer)")
    base_jitter = _number(scene, raw, "base_jitter", 0.3, lambda v: 0 <= v <= 0.5,
                          "0 <= base_jitter <= 0.5, base height spread in base diameters")
    min_flow_velocity = _number(scene, raw, "min_flow_velocity", 0.02, lambda v: v >= 0,
                                "min_flow_velocity >= 0, in (g d)^1/2 (0 disables the check)")
    flow_check_time = _number(scene, raw, "flow_check_time", min(scene.t_end, 40.0), lambda v: v > 0,
                              "flow_check_time > 0: time after the tilt by which the layer must flow")
    thermo_every = _number(scene, raw, "thermo_every", 1.0, lambda v: _is_multiple(v, dt),
                           "a positive multiple of dt (progress and NaN-check interval)")
    # the dumped span must hold the shortest lag twice: one lag over several time origins
    latest_start = scene.t_end - 2.0 * DIFFUSION_LAGS[0]
    diffusion_from = _number(scene, raw, "diffusion_from", None, lambda v: 0 <= v <= latest_start,
                             f"0 <= diffusion_from <= t_end - {2.0 * DIFFUSION_LAGS[0]:g} = {latest_start:g}: "
                             "time from which sphere heights are dumped for the vertical diffusion "
                             "(unset: no dump)")
    return DemSettings(
        box=(float(box[0]), float(box[1])), seed=seed, contact=contact, kn=kn, kt_ratio=kt_ratio,
        friction=friction, restitution=restitution, tangential_damping=tangential_damping, dt=dt,
        t_settle=t_settle, restart_every=restart_every, snapshots_every=snapshots_every,
        bin_width=bin_width, packing_fraction=packing_fraction, base_jitter=base_jitter,
        min_flow_velocity=min_flow_velocity, flow_check_time=flow_check_time,
        thermo_every=thermo_every, diagnostics=diagnostics, size_spread=size_spread,
        diffusion_from=diffusion_from, neighbor=neighbor,
    )
