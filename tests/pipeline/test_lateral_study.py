"""When small spheres reach the base (chute_workflow.percolation) and the lateral summary
(chute_workflow.lateral_study), on profiles built here with a known answer."""
import math

import numpy as np
import pandas as pd
import pytest

from chute_workflow.lateral_study import index_summary
from chute_workflow.percolation import arrival, comparison_row

HEIGHT = 36.0
D_LARGE = 3.0


def profiles(f_of, times=np.arange(2.0, 302.0, 2.0)):
    """A layer of 36 d in 0.5 d bins, f_L(y, t) given, phi uniform (the layer height is 36 d)."""
    y = np.arange(0.25, HEIGHT, 0.5)
    return pd.DataFrame([dict(t=t, y=yy, f_L=f_of(yy, t), phi=0.58) for t in times for yy in y])


def front(y, t):
    """Small spheres sinking as a front from y = 18 at 0.1 d per time unit: LNB, no percolation."""
    return 1.0 if y < 18.0 - 0.1 * t else 0.0


def sieving(y, t):
    """The same layer whose base fills with small spheres from below from t = 20 on."""
    return 0.0 if y < (t - 20.0) * 0.1 else front(y, t)


def test_a_front_reaches_the_base_when_it_gets_there():
    measures = arrival(profiles(front), D_LARGE, HEIGHT)
    # the front enters the base region (y <= one d_L = 3) at t = 150 and holds most of it by t = 168
    assert 150.0 <= measures["t_base"] <= 170.0
    assert measures["y_interface_start"] == pytest.approx(18.0 / HEIGHT, abs=0.02)
    assert measures["f_L_middle_at_t_base"] == pytest.approx(0.0)  # the middle was passed first


def test_percolation_reaches_the_base_first_and_the_model_ratio_says_how_much_later():
    dem = profiles(sieving)
    row = comparison_row(dem, {"model": profiles(front)}, D_LARGE)
    assert row["dem_t_base"] < 40.0 and row["dem_f_L_middle_at_t_base"] == pytest.approx(1.0)
    assert row["model_t_base_over_dem"] > 1.1


def test_a_layer_whose_base_never_fills_has_no_arrival_time():
    measures = arrival(profiles(lambda y, t: 1.0 if y < 18.0 else 0.0), D_LARGE, HEIGHT)
    assert math.isnan(measures["t_base"]) and math.isnan(measures["f_L_middle_at_t_base"])


def test_index_summary_reads_the_early_and_late_flow_and_the_settled_level():
    index = pd.DataFrame({"t": np.arange(0.0, 301.0), "index": np.r_[np.full(101, 0.7), np.full(200, 2.0)],
                          "index_span": 0.5})
    row = index_summary(index)
    assert row["index_t0"] == 0.7 and row["index_early_median"] == 0.7 and row["index_late_median"] == 2.0
    assert row["index_span_late_p95"] == pytest.approx(0.5)
