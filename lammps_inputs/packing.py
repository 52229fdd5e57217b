"""Initial geometry: the frozen bumpy base and the flowing spheres on lattice planes above it.

Base: a triangular lattice of (nearly) touching spheres of the largest flowing diameter
d_b, spacing fitted to the periodic box, each centre raised by a random 0..base_jitter*d_b.
The holes of a touching triangular lattice (radius 0.077 d_b) stop a small sphere up to
r = 6.5, and the bumps are the size of the largest flowing sphere so neither species can
slide over it as an ordered layer; a flat wall under the base (input generation) keeps
anything that still falls through in the box. y = 0 is the mean top of the base spheres.

Flowing spheres sit on square lattice planes with 5% clearance (the paper's "cubic
lattice, no initial contact"), with a random in-plane offset smaller than that
clearance. Each plane holds one species; the arrangement decides the order of planes.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from continuum.scene import Scene, SceneError

from .settings import DemSettings, species_diameters

LATTICE_CLEARANCE = 1.05


class OverlapError(RuntimeError):
    """Two spheres overlap in the generated configuration (would explode in LAMMPS)."""


@dataclass(frozen=True)
class Packing:
    species: np.ndarray     # "B" (base), "S" or "L" per sphere; base spheres first
    diameter: np.ndarray
    position: np.ndarray    # (n, 3), LAMMPS coordinates
    box: tuple[float, float]
    base_diameter: float
    base_reference_z: float  # y = z - base_reference_z
    top_z: float             # highest sphere top

    def count(self, kind: str) -> int:
        return int(np.count_nonzero(self.species == kind))

    @property
    def solid_volume(self) -> float:
        flowing = self.species != "B"
        return float(np.sum(math.pi / 6.0 * self.diameter[flowing] ** 3))

    @property
    def f_large_achieved(self) -> float:
        large = self.species == "L"
        return float(np.sum(self.diameter[large] ** 3) / np.sum(self.diameter[self.species != "B"] ** 3))


def fitted_count(length: float, spacing: float) -> int:
    """How many lattice sites of at least `spacing` fit a periodic length (spacing = L / n)."""
    return max(1, math.floor(length / spacing + 1e-9))


def species_counts(scene: Scene, settings: DemSettings) -> dict[str, int]:
    """Particle numbers so the settled layer is about layer_height thick and large volume is f_L^T."""
    lx, ly = settings.box
    solid = settings.packing_fraction * scene.layer_height * lx * ly
    diameters = species_diameters(scene)
    share = {"S": 1.0 - scene.f_large, "L": scene.f_large} if len(diameters) == 2 else {k: 1.0 for k in diameters}
    counts = {k: max(1, round(share[k] * solid / (math.pi / 6.0 * d ** 3))) for k, d in diameters.items()}
    return counts


def base_spheres(settings: DemSettings, d_base: float, rng: np.random.Generator) -> np.ndarray:
    """Centres of the bumpy base: triangular lattice fitted to the box, random heights."""
    lx, ly = settings.box
    # nearest fit, not floor: base spheres may overlap each other (frozen, never interacting),
    # which only makes the holes smaller; an odd row count leaves one unstaggered seam row
    nx = max(1, round(lx / d_base))
    ny = max(2, round(ly / (d_base * math.sqrt(3.0) / 2.0)))
    ax, ay = lx / nx, ly / ny
    i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    x = (i + 0.5 * (j % 2)).ravel() * ax
    y = j.ravel() * ay
    z = d_base / 2.0 + settings.base_jitter * d_base * rng.random(x.size)
    return np.column_stack([x, y, z])


def layer_blocks(scene: Scene, counts: dict[str, int]) -> list[tuple[str, int]]:
    """(species, number of spheres) per layer, bottom first; each layer of a species gets an
    equal share of it. A single-species scene is one layer whatever its arrangement."""
    if len(counts) == 1:
        return list(counts.items())
    initial = scene.initial
    layers = initial.as_layers()
    if not layers:
        raise SceneError(f"scene '{scene.name}': field 'initial' = {initial.kind!r} is not supported "
                         "by DEM (allowed: lnb | snb | mixed | layer list)")
    blocks = []
    for kind in ("S", "L"):
        n_layers = layers.count(kind)
        share, extra = divmod(counts[kind], n_layers)
        blocks.append([share + (1 if k < extra else 0) for k in range(n_layers)])
    taken = {"S": 0, "L": 0}
    sequence = []
    for kind in layers:
        sequence.append((kind, blocks[0 if kind == "S" else 1][taken[kind]]))
        taken[kind] += 1
    return sequence


class _PlaneBuilder:
    """Stacks square-lattice planes of one species each, fitted to the periodic box."""

    def __init__(self, box: tuple[float, float], floor_z: float, rng: np.random.Generator):
        self.box, self.rng = box, rng
        self.top_z = floor_z  # top of the highest sphere placed so far
        self.points: list[np.ndarray] = []
        self.kinds: list[str] = []
        self.diameters: list[float] = []

    def sites(self, diameter: float) -> int:
        lx, ly = self.box
        return fitted_count(lx, LATTICE_CLEARANCE * diameter) * fitted_count(ly, LATTICE_CLEARANCE * diameter)

    def add_plane(self, kind: str, diameter: float, n: int) -> None:
        lx, ly = self.box
        nx, ny = fitted_count(lx, LATTICE_CLEARANCE * diameter), fitted_count(ly, LATTICE_CLEARANCE * diameter)
        ax, ay = lx / nx, ly / ny
        chosen = self.rng.choice(nx * ny, size=n, replace=False)
        i, j = np.divmod(chosen, ny)
        # in-plane offset below half the clearance on each side: neighbours cannot touch
        wiggle = 0.4 * (min(ax, ay) - diameter)
        x = (i + 0.5) * ax + wiggle * (self.rng.random(n) - 0.5)
        y = (j + 0.5) * ay + wiggle * (self.rng.random(n) - 0.5)
        z = np.full(n, self.top_z + (LATTICE_CLEARANCE - 0.5) * diameter)
        self.points.append(np.column_stack([x % lx, y % ly, z]))
        self.kinds += [kind] * n
        self.diameters += [diameter] * n
        self.top_z = z[0] + diameter / 2.0

    def add_block(self, kind: str, diameter: float, n: int) -> None:
        while n > 0:
            placed = min(n, self.sites(diameter))
            self.add_plane(kind, diameter, placed)
            n -= placed


def build_packing(scene: Scene, settings: DemSettings) -> Packing:
    """Base plus flowing spheres for the scene; checked for overlaps."""
    rng = np.random.default_rng(settings.seed)
    diameters = species_diameters(scene)
    d_base = max(diameters.values())
    base = base_spheres(settings, d_base, rng)
    counts = species_counts(scene, settings)
    builder = _PlaneBuilder(settings.box, float(base[:, 2].max() + d_base / 2.0), rng)
    if len(counts) > 1 and scene.initial.kind == "mixed":
        # interleave plane by plane, always adding the species furthest behind its total,
        # so every height holds both species in the global proportion
        left = dict(counts)
        while any(left.values()):
            lagging = max((k for k in left if left[k]), key=lambda k: left[k] / counts[k])
            placed = min(left[lagging], builder.sites(diameters[lagging]))
            builder.add_plane(lagging, diameters[lagging], placed)
            left[lagging] -= placed
    else:
        for kind, n in layer_blocks(scene, counts):
            builder.add_block(kind, diameters[kind], n)
    packing = Packing(
        species=np.array(["B"] * len(base) + builder.kinds),
        diameter=np.concatenate([np.full(len(base), d_base), builder.diameters]),
        position=np.vstack([base] + builder.points),
        box=settings.box,
        base_diameter=d_base,
        base_reference_z=float(base[:, 2].mean() + d_base / 2.0),
        top_z=builder.top_z,
    )
    check_no_overlaps(packing)
    return packing


def check_no_overlaps(packing: Packing) -> None:
    """Raise OverlapError naming the first overlapping pair (base-base pairs never interact)."""
    lx, ly = packing.box
    pos = packing.position.copy()
    pos[:, 0] %= lx
    pos[:, 1] %= ly
    z_period = 4.0 * (pos[:, 2].max() + packing.diameter.max())  # no z wrap within reach
    tree = cKDTree(pos, boxsize=[lx, ly, z_period])
    pairs = tree.query_pairs(r=float(packing.diameter.max()), output_type="ndarray")
    if len(pairs) == 0:
        return
    i, j = pairs[:, 0], pairs[:, 1]
    delta = pos[i] - pos[j]
    delta[:, 0] -= lx * np.round(delta[:, 0] / lx)
    delta[:, 1] -= ly * np.round(delta[:, 1] / ly)
    gap = np.linalg.norm(delta, axis=1) - (packing.diameter[i] + packing.diameter[j]) / 2.0
    interacting = (packing.species[i] != "B") | (packing.species[j] != "B")
    bad = np.flatnonzero(interacting & (gap < -1e-9))
    if bad.size:
        a, b = i[bad[0]], j[bad[0]]
        raise OverlapError(
            f"{bad.size} overlapping pairs at creation; first: atoms {a + 1} ({packing.species[a]}) and "
            f"{b + 1} ({packing.species[b]}) at {pos[a].round(3).tolist()} and {pos[b].round(3).tolist()}, "
            f"overlap {-gap[bad[0]]:.3g} d")
