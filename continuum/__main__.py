"""Command line: python -m continuum SCENE.yaml --out DIR [--quiet]."""
from __future__ import annotations

import argparse
import sys
import time

from chute_core.scene import SceneError, load_scene
from .solver import run_scene

DESCRIPTION = """\
Solve the 1D transient two-way coupled segregation model (momentum with mu(I) rheology and
dilatancy, plus the segregation-diffusion equation) for one scene and write the data-contract
files DIR/profiles.csv, DIR/timeseries.csv (source = continuum) and DIR/run.json (every
parameter used, solver statistics, wall and CPU time, conservation error, status).

The scene is a YAML file with the fixed keys of the README's "Scenes" (name, size_ratio, f_large,
angle_deg, layer_height, initial, t_end, output_every), optional `params` (closure parameter
overrides: mu_s mu_m I0 phi_max beta a b c k A B c1 c2 R1 R2 a0 a1) and an optional
`continuum:` mapping of numerics: cells (200), rtol (1e-6), atol (1e-7), eps (1e-4, stress
regularisation), phi_min (0.1, dilatancy floor), average (true: each output is the mean over
(t - 2, t]), first_step (1e-3), scheme (muscl: second-order segregation flux; upwind: first
order), solid_volume_per_area (sets the amount of material instead of layer_height),
prescribed_velocity (profiles.csv with t, y, v_x: one-way mode, no momentum equation),
max_steps, wall_limit_s (1800: then status stopped, outputs so far written), memory_limit_gb
(4: a scene whose outputs would take more is refused before solving).

Exit status: 0 solved (run.json status steady, transient, at_rest or no_steady_state), 1
integration failed or stopped at the wall limit (status failed or stopped, outputs up to then),
2 invalid scene (nothing solved).
"""


class _Progress:
    """Progress on stderr: one line refreshed every half second on a terminal; into a log (not
    a terminal) a new line every 10 s, so a long pipeline job shows how far it is."""

    def __init__(self, t_end: float):
        self.t_end, self.last, self.start = t_end, 0.0, time.perf_counter()
        self.terminal = sys.stderr.isatty()
        self.every = 0.5 if self.terminal else 10.0

    def __call__(self, t: float) -> None:
        now = time.perf_counter()
        if now - self.last < self.every and (t < self.t_end or not self.terminal):
            return
        self.last = now
        done = t / self.t_end
        bar = "#" * int(30 * done)
        line = f"[{bar:<30}] t = {t:10.4g} / {self.t_end:g}  {100 * done:5.1f}%  {now - self.start:6.1f} s"
        if self.terminal:
            sys.stderr.write("\r" + line + ("\n" if t >= self.t_end else ""))
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m continuum", description=DESCRIPTION,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene", help="scene YAML file")
    parser.add_argument("--out", required=True, metavar="DIR",
                        help="output directory (created; profiles.csv, timeseries.csv, run.json)")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress and no summary on stderr (warnings still shown)")
    args = parser.parse_args(argv)
    try:
        scene = load_scene(args.scene)
    except SceneError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    progress = None if args.quiet else _Progress(scene.t_end)
    warn = lambda message: print(f"warning: {message}", file=sys.stderr)
    try:
        record = run_scene(scene, args.out, progress=progress, warn=warn)
    except SceneError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if not args.quiet:
        s = record["solver"]
        print(f"{scene.name}: status {record['status']}, {s['steps']} steps, wall {record['wall_s']:.2f} s, "
              f"conservation error {record['conservation']['relative_error']:.1e}; wrote {args.out}",
              file=sys.stderr)
    return 1 if record["status"] in ("failed", "stopped") else 0


if __name__ == "__main__":
    sys.exit(main())
