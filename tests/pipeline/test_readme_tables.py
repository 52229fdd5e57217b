"""The README's validation table is what the committed validation table gives."""
import pandas as pd

from chute_workflow.tables import END, START, closure_markdown, readme_with_tables, validation_markdown
from tests.helpers import REPO


def test_readme_tables_match_the_committed_results():
    readme = (REPO / "README.md").read_text()
    assert readme == readme_with_tables(readme), "stale: run `python -m chute_workflow.tables` and commit README.md"


def test_the_table_says_missed_where_a_held_back_scene_misses():
    table = pd.DataFrame([dict(scene="a", role="held_back", size_ratio=2.0, ycom_L_error=0.02, ycom_S_error=0.04,
                               oneway_ycom_error=0.05, f_L_profile_error=0.1, v_x_profile_error=0.1,
                               goal="ycom_error <= 0.03", goal_met=False, t_end=1000.0, steady=False,
                               dem_cpu_s=100.0, continuum_wall_s=1.0),
                          dict(scene="b", role="held_back", size_ratio=3.0, ycom_L_error=0.2, ycom_S_error=0.1,
                               oneway_ycom_error=0.2, f_L_profile_error=0.2, v_x_profile_error=0.2, goal=None,
                               goal_met=None, t_end=1000.0, steady=True, dem_cpu_s=100.0, continuum_wall_s=1.0)])
    block = validation_markdown(table)
    assert block.startswith(START) and block.endswith(END)
    assert "| a | held_back | 2 | 0.020 / 0.040 | 0.050 |" in block and "**missed**" in block
    assert "| b | held_back | 3 |" in block and "reported as is" in block and "| yes |" in block


def test_the_closure_table_reports_worst_errors_by_size_ratio_and_marks_the_chosen_form():
    forms = pd.DataFrame([dict(form="paper", fitted="c", c=1.0, c_std_jackknife=0.1, cv_score=0.05, chosen=False),
                          dict(form="size_ratio", fitted="c q", c=1.5, q=0.8, c_std_jackknife=0.2,
                               q_std_jackknife=0.05, cv_score=0.02, chosen=True)])
    rows = []
    for form, offset in (("paper", 0.0), ("size_ratio", -0.01)):
        rows += [dict(form=form, scene="t", role="training", size_ratio=1.5, ycom_error=0.02 + offset, steady_ycom_error=None),
                 dict(form=form, scene="a", role="held_back", size_ratio=2.0, ycom_error=0.03 + offset, steady_ycom_error=0.04),
                 dict(form=form, scene="b", role="held_back", size_ratio=1.5, ycom_error=0.01, steady_ycom_error=None),
                 dict(form=form, scene="c", role="held_back", size_ratio=3.0, ycom_error=0.2 + offset, steady_ycom_error=None)]
    block = closure_markdown(forms, pd.DataFrame(rows))
    assert "| paper | c = 1 ± 0.1 | 0.050 | 0.020 | 0.030 | - | 0.200 | 0.040 | - |" in block
    assert "| size_ratio | c = 1.5 ± 0.2, q = 0.8 ± 0.05 | 0.020 | 0.010 | 0.020 | - | 0.190 | 0.040 | **yes** |" in block
