"""No LAMMPS: dem: validation, packing (counts, overlaps, periodic fit), generated inputs, kernels."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import yaml

from chute_core.scene import SceneError, load_scene
from lammps_inputs import generate, load_dem_settings, run_scene
from lammps_inputs.binning import (height_series, read_dump_heights, spreading_matrix, sphere_fraction_below,
                                   vertical_msd)
from lammps_inputs.generate import read_setup
from lammps_inputs.packing import OverlapError, Packing, build_packing, check_no_overlaps
from lammps_inputs.settings import contact_time, hooke_damping, restitution_of_pair

from .conftest import tiny_scene


@pytest.mark.parametrize("field, value", [
    ("box", [3.9, 20]), ("box", "big"), ("seed", -1), ("contact", "hertz"), ("dt", 0.01),
    ("dt", 0.00015), ("restart_every", 3), ("bin_width", 0), ("base_jitter", 2), ("wall", True),
    ("diagnostics", "yes"), ("restitution", 1.5), ("diffusion_from", -1), ("diffusion_from", 39),
    ("diffusion_from", "late"), ("neighbor", "nsq"),
])
def test_invalid_dem_field_fails_before_lammps_naming_the_field(tmp_path, field, value):
    scene = tiny_scene(dem={field: value})
    with pytest.raises(SceneError, match=rf"dem\.{field}"):
        run_scene(scene, tmp_path / "out")
    assert not (tmp_path / "out").exists()  # nothing generated, LAMMPS never started


@pytest.mark.parametrize("r, f_large, initial", [
    (2.0, 0.5, "lnb"), (1.5, 0.25, "snb"), (3.0, 0.75, "mixed"), (1.5, 0.5, "LSLS"), (2.5, 0.5, "LSL"),
    (1.0, 0.0, "mixed"), (2.0, 1.0, "lnb"),
])
def test_packing_has_target_composition_and_no_overlaps(r, f_large, initial):
    scene = load_scene(tiny_scene(size_ratio=r, f_large=f_large, initial=initial, dem={"box": [7, 6.3]}))
    packing = build_packing(scene, load_dem_settings(scene))  # raises OverlapError on any overlap
    if r > 1.0:
        assert packing.f_large_achieved == pytest.approx(f_large, abs=0.03)
    flowing = packing.species != "B"
    assert (packing.position[flowing, 2] > packing.base_reference_z - packing.base_diameter).all()
    assert (packing.position[:, :2] >= 0).all() and (packing.position[:, 0] < 7).all()


def test_layer_order_follows_the_arrangement():
    for initial, low, high in [("lnb", "L", "S"), ("snb", "S", "L")]:
        scene = load_scene(tiny_scene(initial=initial))
        packing = build_packing(scene, load_dem_settings(scene))
        z = packing.position[:, 2]
        assert z[packing.species == low].mean() < z[packing.species == high].mean()


def test_overlap_across_the_periodic_boundary_is_caught():
    packing = Packing(species=np.array(["S", "S"]), diameter=np.array([1.0, 1.0]),
                      position=np.array([[0.2, 3.0, 5.0], [5.6, 3.0, 5.0]]), box=(6.0, 6.0),
                      base_diameter=1.0, base_reference_z=0.0, top_z=5.5)
    with pytest.raises(OverlapError, match="atoms 1 .* and 2"):
        check_no_overlaps(packing)


def test_monodisperse_input_has_one_atom_type_and_no_species_split(tmp_path):
    scene = load_scene(tiny_scene(size_ratio=1.0, f_large=0.0, initial="mixed"))
    generate(scene, tmp_path)
    assert "1 atom types" in (tmp_path / "chute.data").read_text()
    chute = (tmp_path / "in.chute").read_text()
    assert "type==" not in chute and "ycom_L" not in chute and "dump" not in chute
    assert "group           large" not in (tmp_path / "in.settle").read_text()


def test_bidisperse_input_bins_both_species_and_dumps_only_on_request(tmp_path):
    scene = load_scene(tiny_scene(dem={"snapshots_every": 1.0}))
    generate(scene, tmp_path)
    chute = (tmp_path / "in.chute").read_text()
    assert "2 atom types" in (tmp_path / "chute.data").read_text()
    assert "v_volume_L" in chute and "v_ycom_S" in chute and "dump            snapshots" in chute


def test_diffusion_dump_only_on_request_every_half_time_unit_from_its_start(tmp_path):
    generate(load_scene(tiny_scene()), tmp_path / "off")
    assert "diffusion" not in (tmp_path / "off" / "in.chute").read_text()
    assert read_setup(tmp_path / "off")["diffusion"] is None
    generate(load_scene(tiny_scene(dem={"diffusion_from": 12})), tmp_path / "on")
    setup = read_setup(tmp_path / "on")
    every = round(0.5 / setup["schedule"]["dt"])
    assert setup["diffusion"] == {"from": 12.0, "interval": 0.5, "every_steps": every}
    chute = (tmp_path / "on" / "in.chute").read_text()
    assert f"dump            diffusion flow custom {every} diffusion.dump id z" in chute
    assert f"append yes delay {24 * every}" in chute


def dump_frame(step: int, ids, z) -> str:
    rows = "".join(f"{i} {h:.6g}\n" for i, h in zip(ids, z))
    return (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(ids)}\nITEM: BOX BOUNDS pp pp fm\n"
            f"0 6\n0 6\n-0.5 20\nITEM: ATOMS id z\n{rows}")


def test_dump_reader_keeps_the_later_copy_and_skips_a_frame_cut_short(tmp_path):
    dump = tmp_path / "diffusion.dump"
    # a killed invocation wrote step 20 (wrong) and half of step 30; the resume rewrote both
    dump.write_text(dump_frame(10, [2, 1], [1.0, 2.0]) + dump_frame(20, [1, 2], [9.0, 9.0])
                    + dump_frame(30, [1, 2], [3.0, 4.0])[:-6] + dump_frame(20, [1, 2], [2.5, 1.5])
                    + dump_frame(30, [2, 1], [2.0, 3.0]))
    frames = read_dump_heights(dump)
    assert sorted(frames) == [10, 20, 30]
    heights = height_series(frames, {"diffusion": {"every_steps": 10}, "base_reference_z": 0.5})
    assert heights.tolist() == [[1.5, 0.5], [2.0, 1.0], [2.5, 1.5]]  # ids in order, y = z - y0
    del frames[20]
    with pytest.raises(RuntimeError, match="not one every 10 steps"):
        height_series(frames, {"diffusion": {"every_steps": 10}, "base_reference_z": 0.5})


def test_vertical_msd_of_a_random_walk_is_two_d_tau_in_its_height_bin():
    """Independent Gaussian steps of variance 2 D dt: msd_y = 2 D tau exactly in expectation;
    with 400 walkers over 2000 frames the relative error is about 1% at tau = 8."""
    rng = np.random.default_rng(3)
    diffusivity, interval = 0.01, 0.5
    steps = rng.normal(0.0, np.sqrt(2 * diffusivity * interval), size=(2000, 400))
    heights = 30.3 + np.cumsum(steps, axis=0)  # 4.5 d rms at the end: never below y = 0
    table = vertical_msd(heights, interval, (1.0, 4.0, 8.0, 2000.0), 1.0)
    assert sorted(table["tau"].unique()) == [1.0, 4.0, 8.0]  # a lag over half the span is left out
    for tau, group in table.groupby("tau"):
        pooled = (group["msd_y"] * group["count"]).sum() / group["count"].sum()
        assert pooled == pytest.approx(2 * diffusivity * tau, rel=0.05)
    assert table.groupby("tau")["count"].sum()[1.0] == 400 * (2000 - 2)


def test_generation_is_deterministic(tmp_path):
    scene = load_scene(tiny_scene())
    generate(scene, tmp_path / "a")
    generate(scene, tmp_path / "b")
    for name in ("chute.data", "in.chute", "in.settle", "in.contact"):
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text()


def test_hooke_history_restitution_is_mass_dependent_and_granular_is_not(tmp_path):
    gamma = hooke_damping(2e5, 0.88, 0.5)
    assert restitution_of_pair(2e5, gamma, 0.5) == pytest.approx(0.88)
    assert restitution_of_pair(2e5, gamma, 4.0) == pytest.approx(0.70, abs=0.01)  # large-large at r = 2
    assert contact_time(2e5, 0.88, 0.5) == pytest.approx(5e-3, rel=0.01)
    generate(load_scene(tiny_scene()), tmp_path)
    assert "damping coeff_restitution" in (tmp_path / "in.contact").read_text()


def test_spreading_keeps_each_sphere_volume():
    assert sphere_fraction_below(np.array([-1.0, 0.0, 1.0]), 2.0) == pytest.approx([0.0, 0.5, 1.0])
    spread = spreading_matrix(40, 0.25, 2.0)
    assert spread[:, 10:30].sum(axis=0) == pytest.approx(1.0)
    assert (spread[:, 20] > 0).sum() >= 8  # a d = 2 sphere reaches over 8 bins of 0.25


def test_mixed_arrangement_holds_both_species_at_every_height():
    scene = load_scene(tiny_scene(initial="mixed", dem={"box": [8, 8]}))
    packing = build_packing(scene, load_dem_settings(scene))
    flowing = packing.species != "B"
    z, kind, volume = packing.position[flowing, 2], packing.species[flowing], packing.diameter[flowing] ** 3
    middle = np.median(z)
    for half in (z < middle, z >= middle):
        assert volume[half & (kind == "L")].sum() / volume[half].sum() == pytest.approx(0.5, abs=0.15)


def test_generate_cli_writes_the_inputs_and_nothing_else(tmp_path):
    scene_file = tmp_path / "scene.yaml"
    scene_file.write_text(yaml.safe_dump(tiny_scene()))
    subprocess.run([sys.executable, "-m", "lammps_inputs", "generate", str(scene_file), "--out",
                    str(tmp_path / "dem")], check=True)
    assert sorted(p.name for p in (tmp_path / "dem").iterdir()) == sorted(
        ["chute.data", "in.contact", "in.settle", "in.chute", "dem_setup.json"])
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(tiny_scene(dem={"bin_width": -1})))
    done = subprocess.run([sys.executable, "-m", "lammps_inputs", "run", str(bad), "--out", str(tmp_path / "x")],
                          capture_output=True, text=True)
    assert done.returncode == 1 and "dem.bin_width" in done.stderr and not (tmp_path / "x").exists()


def test_neighbor_multi_only_on_request_in_both_stages(tmp_path):
    default = generate(load_scene(tiny_scene()), tmp_path / "bin")
    multi = generate(load_scene(tiny_scene(dem={"neighbor": "multi"})), tmp_path / "multi")
    assert default["settings"]["neighbor"] == "bin" and multi["settings"]["neighbor"] == "multi"
    for stage in ("in.settle", "in.chute"):
        bin_text, multi_text = ((tmp_path / d / stage).read_text() for d in ("bin", "multi"))
        assert "neighbor        0.2 bin" in bin_text and "mode multi" not in bin_text
        assert "neighbor        0.2 multi" in multi_text and "comm_modify     mode multi vel yes" in multi_text
