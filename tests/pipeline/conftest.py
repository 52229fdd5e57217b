"""Fixtures shared by the pipeline tests."""
import os
import shutil
import subprocess

import pytest


@pytest.fixture(scope="session")
def chromium():
    """Debian's chromium, installed where missing (as root with apt-get), else skipped."""
    found = shutil.which("chromium")
    if not found and os.geteuid() == 0 and shutil.which("apt-get"):
        subprocess.run(["apt-get", "install", "-y", "-q", "--no-install-recommends", "chromium"],
                       capture_output=True, env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"), timeout=900)
        found = shutil.which("chromium")
    if not found:
        pytest.skip("no chromium, and it cannot be installed here (needs root and apt-get)")
    return found
