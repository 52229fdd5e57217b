"""The README's validation table is what the committed validation table gives."""
import pandas as pd

from chute_workflow.tables import END, START, TABLE, validation_markdown, with_table
from tests.helpers import REPO


def test_readme_validation_table_matches_the_committed_results():
    readme = (REPO / "README.md").read_text()
    expected = with_table(readme, validation_markdown(pd.read_csv(TABLE)))
    assert readme == expected, "stale: run `python -m chute_workflow.tables` and commit README.md"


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
