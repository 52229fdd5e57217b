"""The repository stands alone: no file refers to a document or folder a user of it does not
have (the project's working notes, the paper's source among them). The model's own description
is docs/model.md; the paper is cited by authors and title (README, CITATION.cff)."""
import re
import subprocess

from tests.helpers import REPO

# a reference to a working note (SPEC, SPEC.md) or to a folder outside the repository
OUTSIDE = re.compile(r"\bSPEC\b|SPEC\.md|\bshared/|\bseeds/|/work/|\.\./\.\./\.\.")
THIS_FILE = "tests/test_self_contained.py"


def tracked_text_files():
    names = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True).stdout.split()
    for name in names:
        path = REPO / name
        if name == THIS_FILE or not path.is_file() or path.stat().st_size > 2_000_000:
            continue
        data = path.read_bytes()
        if b"\0" not in data[:4096]:  # text, not an image or a restart file
            yield name, data.decode("utf-8", errors="replace")


def test_no_file_refers_to_anything_outside_the_repository():
    found = [f"{name}:{number}: {line.strip()[:120]}"
             for name, text in tracked_text_files()
             for number, line in enumerate(text.splitlines(), 1) if OUTSIDE.search(line)]
    assert not found, "references to files a user does not have:\n" + "\n".join(found)


def test_the_paper_licence_and_citation_are_in_the_repository():
    cff = (REPO / "CITATION.cff").read_text()
    title = "Transient segregation of bi-disperse granular mixtures in a periodic chute flow"
    assert title in cff and "Kumawat" in cff and "Tripathi" in cff
    assert title in (REPO / "docs/model.md").read_text() or title in (REPO / "README.md").read_text()
    assert (REPO / "LICENSE").read_text().startswith("MIT License")
    assert "docs/model.md" in (REPO / "README.md").read_text()


def test_every_relative_link_of_the_readme_and_docs_resolves():
    """The README is short and sends a reader to docs/: a moved page must not leave a dead link."""
    pages = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md")), REPO / "continuum/README.md",
             REPO / "lammps_inputs/README.md"]
    dead = [f"{page.relative_to(REPO)}: {target}" for page in pages
            for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text())
            if not target.startswith(("http://", "https://")) and not (page.parent / target).exists()]
    assert not dead, dead


def test_the_readme_is_a_front_door_not_a_results_paper():
    assert len((REPO / "README.md").read_text().splitlines()) <= 200
