"""A report as a reader's browser draws it: headless Chromium at 1280 px wide (stdlib only).

    python scripts/screenshot.py results/report/report.html docs/report/default.png [--height 1800]

`make screenshot NAME=default` after `make run`, `make screenshot NAME=campaign` after
`make validation` (both runs write results/report/report.html). Chromium is Debian's
(`apt-get install chromium`); the tests install it the same way.
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars"]
WIDTH = 1280


def screenshot(report: Path, out: Path, height: int) -> None:
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        raise SystemExit("screenshot: no chromium on PATH (Debian: apt-get install chromium)")
    if not report.is_file():
        raise SystemExit(f"screenshot: {report} does not exist (make run, or make validation, writes it)")
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as profile:
        shot = Path(profile) / "shot.png"
        subprocess.run([chromium, *FLAGS, f"--user-data-dir={profile}/user", f"--window-size={WIDTH},{height}",
                        f"--screenshot={shot}", report.resolve().as_uri()], capture_output=True, timeout=180, check=True)
        temporary = out.with_name(f".{out.name}.tmp{os.getpid()}")
        shutil.copyfile(shot, temporary)
        temporary.replace(out)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("report", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("--height", type=int, default=1800, help="window height in px (what the shot shows)")
    args = parser.parse_args(argv)
    screenshot(args.report, args.out, args.height)
    print(f"wrote {args.out} ({WIDTH} px wide) from {args.report}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
