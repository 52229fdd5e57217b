"""A contract file written to a full disk: a clear error naming the file and the space, and
nothing left behind that could look complete (a real full file system: a 64 KiB tmpfs)."""
from __future__ import annotations

import os
import subprocess

import numpy as np
import pytest

from chute_core.contract import NoSpaceError, write_profiles


@pytest.fixture
def tiny_disk(tmp_path):
    mount = tmp_path / "disk"
    mount.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mount)],
                                           capture_output=True).returncode != 0:
        pytest.skip("mounting a small tmpfs needs root and mount(8)")
    yield mount
    subprocess.run(["umount", str(mount)], check=True)


def test_a_full_disk_leaves_no_contract_file_and_says_so(tiny_disk):
    rows = 20_000  # about 1.5 MB of CSV text, 25 times the disk
    frame = {"source": "dem", "t": np.repeat(np.arange(100.0), rows // 100), "y": np.tile(np.arange(rows // 100.0), 100),
             "f_L": np.random.default_rng(0).random(rows)}
    target = tiny_disk / "profiles.csv"
    with pytest.raises(NoSpaceError, match=r"profiles\.csv: no space left on its disk after .* MB") as info:
        write_profiles(frame, target)
    assert "nothing was written" in str(info.value)
    assert list(tiny_disk.iterdir()) == []  # neither the file nor its temporary
