"""python -m chute_core: write the scene schema and the scene reference page from the field table."""
import argparse
from pathlib import Path

from .fields import reference_markdown, schema_text

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m chute_core", description=__doc__)
    parser.add_argument("--schema", default=ROOT / "workflow/schemas/scene.schema.yaml", type=Path)
    parser.add_argument("--reference", default=ROOT / "docs/scene_reference.md", type=Path)
    args = parser.parse_args(argv)
    args.schema.write_text(schema_text())
    args.reference.parent.mkdir(parents=True, exist_ok=True)
    args.reference.write_text(reference_markdown())
    print(f"wrote {args.schema} and {args.reference}")


if __name__ == "__main__":
    main()
