"""The SLURM test profile is the site profile but for what the one-node test cluster lacks, so
the cluster test (tests/cluster) proves the profile users run; and both profiles' texts name the
rules that become SLURM jobs."""
import re

import yaml

from tests.helpers import REPO
from tests.pipeline.test_workflow import HEAVY_RULES

# Every key profiles/slurm-test changes, with why (its header says the same).
TEST_CLUSTER_CHANGES = {
    "jobs": "one small node",
    "latency-wait": "one small node",
    "retries": "one small node",
    "slurm-no-account": "no accounting database",
    "slurm-status-command": "no accounting database: job states from squeue",
    "slurm-init-seconds-before-status-checks": "short jobs",
    "default-resources.slurm_account": "no accounting database",
    "default-resources.slurm_partition": "the test cluster's partition",
}


def flat(mapping: dict, prefix: str = "") -> dict:
    """{dotted key: value} of a nested mapping."""
    items = {}
    for key, value in mapping.items():
        if isinstance(value, dict):
            items.update(flat(value, f"{prefix}{key}."))
        else:
            items[f"{prefix}{key}"] = value
    return items


def profile(name: str) -> dict:
    return flat(yaml.safe_load((REPO / "profiles" / name / "config.yaml").read_text()))


def test_the_test_profile_differs_from_the_site_profile_only_in_the_documented_keys():
    site, test = profile("slurm"), profile("slurm-test")
    differing = {key for key in site.keys() | test.keys() if site.get(key, "absent") != test.get(key, "absent")}
    assert differing == set(TEST_CLUSTER_CHANGES), {"undocumented": differing - set(TEST_CLUSTER_CHANGES),
                                                    "documented but equal": set(TEST_CLUSTER_CHANGES) - differing}


def test_the_profile_and_the_readme_name_every_rule_that_becomes_a_slurm_job():
    for path in (REPO / "profiles/slurm/config.yaml", REPO / "README.md"):
        sentence = re.search(r"Only (.+?) become SLURM jobs", " ".join(path.read_text().split())).group(1)
        assert set(re.findall(r"\w+", sentence)) - {"and"} == HEAVY_RULES, path
