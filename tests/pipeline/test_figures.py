"""The f_L figure's long-window panel on synthetic DEM-like and model-like profiles with known
window means: the window rule, the averaging, the seed band, and the figure drawn from files."""
import json

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import PolyCollection

from tests.helpers import workflow_script

figures = workflow_script("figures")

RUN = 1000.0
DEM_TIMES = np.arange(2.0, RUN + 1.0, 2.0)  # 2-time-unit windows, as the DEM writes them
BINS = np.arange(0.25, 24.0, 0.5)  # DEM bin centres
MODEL_GRID = np.linspace(0.06, 24.2, 200)  # the model's own cells, not the DEM bins


def linear_in_t(t, y):
    """An f_L(t, y) whose mean over a window symmetric in its sample times is its value at the middle."""
    return 0.2 + 0.0004 * t + 0.01 * y


def profiles(source, times, heights, f_of):
    t, y = np.meshgrid(times, heights, indexing="ij")
    return pd.DataFrame(dict(source=source, t=t.ravel(), y=y.ravel(), f_L=f_of(t, y).ravel(), v_x=y.ravel(),
                             phi=0.58, tau=1.0, I=0.1))


def test_long_window_is_a_fifth_of_the_run_at_least_twenty_and_clipped():
    assert figures.long_window(500.0, 2.0, RUN) == (400.0, 600.0)
    assert figures.long_window(30.0, 2.0, RUN) == (2.0, 130.0)  # clipped at the first shared time
    assert figures.long_window(RUN, 2.0, RUN) == (900.0, RUN)  # and at the end of the run
    assert figures.long_window(25.0, 2.0, 50.0) == (15.0, 35.0)  # a short run: 20 time units


def test_a_profile_linear_in_t_averages_to_its_mid_window_value():
    dem = profiles("dem", DEM_TIMES, BINS, linear_in_t)
    model = profiles("continuum", np.arange(0.0, RUN + 1.0, 4.0), MODEL_GRID, linear_in_t)
    for window, middle in (((400.0, 600.0), 500.0), ((900.0, RUN), 950.0), ((2.0, 130.0), 66.0)):
        for frame in (dem, model):  # the model interpolated onto the DEM bins, linear in y: exact
            mean = figures.window_mean(frame, "f_L", window, BINS)
            assert mean == pytest.approx(linear_in_t(middle, BINS), abs=1e-12)


def test_window_mean_uses_only_the_times_that_reach_a_height():
    dem = profiles("dem", DEM_TIMES, BINS, linear_in_t)
    surface = dem[(dem["y"] < 23.0) | (dem["t"] > 500)]  # the top bin filled only after t = 500
    mean = figures.window_mean(surface, "f_L", (400.0, 600.0), BINS)
    assert mean[-1] == pytest.approx(linear_in_t(551.0, BINS[-1]))  # the mean of t = 502 .. 600
    assert mean[0] == pytest.approx(linear_in_t(500.0, BINS[0]))
    above = figures.window_mean(surface, "f_L", (400.0, 600.0), np.array([30.0]))
    assert np.isnan(above).all()  # above every window's layer: no value, no padding


def test_seed_band_holds_both_seeds_and_only_where_both_measure():
    first = figures.window_mean(profiles("dem", DEM_TIMES, BINS, linear_in_t), "f_L", (400.0, 600.0), BINS)
    second = figures.window_mean(profiles("dem", DEM_TIMES, BINS[:-2], lambda t, y: linear_in_t(t, y) + 0.05),
                                 "f_L", (400.0, 600.0), BINS)
    low, high = figures.seed_band([first, second])
    both = slice(None, -2)
    assert low[both] == pytest.approx(first[both]) and high[both] == pytest.approx(second[both])
    assert np.isnan(low[-2:]).all() and np.isnan(high[-2:]).all()


def test_long_window_panel_draws_one_seed_band_per_time_around_both_seeds():
    dem = profiles("dem", DEM_TIMES, BINS, linear_in_t)
    replica = profiles("dem", DEM_TIMES, BINS, lambda t, y: linear_in_t(t, y) - 0.05)
    model = profiles("continuum", DEM_TIMES, MODEL_GRID, linear_in_t)
    times = np.array([100.0, 500.0, RUN])
    fig, ax = plt.subplots()
    figures.long_window_axes(ax, {"dem": dem, "continuum": model}, [replica], "f_L", times)
    bands = [c for c in ax.collections if isinstance(c, PolyCollection)]
    assert len(bands) == len(times)
    for band, t in zip(bands, times):
        middle = np.mean(figures.long_window(t, 2.0, RUN))
        x = band.get_paths()[0].vertices[:, 0]
        assert x.min() == pytest.approx(linear_in_t(middle, BINS[0]) - 0.05)
        assert x.max() == pytest.approx(linear_in_t(middle, BINS[-1]))
    labels = ax.get_legend_handles_labels()[1]
    assert labels == ["t = 100 (mean 2–200)", "t = 500 (mean 400–600)", "t = 1000 (mean 900–1000)"]
    plt.close(fig)


def test_f_L_figure_from_the_rules_files_with_a_replica(tmp_path):
    files = {}
    for source, times, heights, shift in (("dem", DEM_TIMES, BINS, 0.0), ("continuum", DEM_TIMES, MODEL_GRID, 0.3)):
        table = profiles(source, times, heights - shift, linear_in_t)
        files[f"{source}_profiles"] = tmp_path / f"{source}_profiles.csv"
        table.to_csv(files[f"{source}_profiles"], index=False)
        files[f"{source}_timeseries"] = tmp_path / f"{source}_timeseries.csv"
        pd.DataFrame(dict(source=source, t=times, ycom_L=8.0, ycom_S=14.0, v_avg=10.0)).to_csv(
            files[f"{source}_timeseries"], index=False)
    files["alignment"] = tmp_path / "alignment.json"
    files["alignment"].write_text(json.dumps({"base_offset": 0.3}))
    files["replica_profiles"] = [tmp_path / "replica_profiles.csv"]
    profiles("dem", DEM_TIMES, BINS, lambda t, y: linear_in_t(t, y) + 0.02).to_csv(files["replica_profiles"][0],
                                                                                   index=False)
    files["replica_timeseries"] = [files["dem_timeseries"]]
    names = ("f_L_profiles", "v_x_profiles", "ycom", "v_avg", "I_tau_profiles")
    outputs = {name: tmp_path / f"{name}.png" for name in names}
    figures.main("synthetic", files, outputs, 5)
    assert all(path.stat().st_size > 5000 for path in outputs.values())
    height, width = plt.imread(outputs["f_L_profiles"]).shape[:2]
    assert width > 1.5 * height  # the long-window panel sits beside the output-time panel


def test_model_band_is_moved_into_dem_coordinates_like_the_model_line(tmp_path):
    band = pd.DataFrame(dict(t=[2.0, 4.0], ycom_L_low=[7.9, 7.8], ycom_L_high=[8.1, 8.2], ycom_S_low=[13.9, 13.8],
                             ycom_S_high=[14.1, 14.2]))
    band.to_csv(tmp_path / "ycom_band.csv", index=False)
    (tmp_path / "alignment.json").write_text(json.dumps({"base_offset": 0.3}))
    moved = figures.model_band({"model_band": tmp_path / "ycom_band.csv", "alignment": tmp_path / "alignment.json"})
    assert np.allclose(moved["ycom_L_high"], [8.4, 8.5]) and np.allclose(moved["t"], [2.0, 4.0])
    assert figures.model_band({}) is None
    series = {"dem": pd.DataFrame(dict(t=[2.0, 4.0], ycom_L=[8.0, 8.1], ycom_S=[14.0, 14.0])),
              "continuum": pd.DataFrame(dict(t=[2.0, 4.0], ycom_L=[8.3, 8.4], ycom_S=[14.3, 14.2]))}
    figures.series_figure(series, [("ycom_L", "tab:blue", "large"), ("ycom_S", "tab:olive", "small")],
                          tmp_path / "ycom.png", "band", "ycom", band=moved)
    assert (tmp_path / "ycom.png").stat().st_size > 5000
