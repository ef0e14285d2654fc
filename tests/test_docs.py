"""The documentation: README lists every page, and nothing points outside the repository."""

from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: Path fragments that would name files outside the repository.
OUTSIDE = ("../shared", "DESIGN.md", "/work/")


def tracked_text_files() -> list[Path]:
    listed = subprocess.run(
        ["git", "ls-files", "*.py", "*.md", "*.toml", "scripts/*"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    return [ROOT / name for name in listed if (ROOT / name).is_file()]


def test_the_readme_documentation_table_lists_every_page_of_docs() -> None:
    readme = (ROOT / "README.md").read_text()
    table = readme[readme.index("## Documentation") :]
    pages = sorted(path.name for path in (ROOT / "docs").glob("*.md"))
    assert [page for page in pages if f"| `docs/{page}` |" not in table] == []


def test_no_tracked_file_refers_to_files_outside_the_repository() -> None:
    found = [
        f"{path.relative_to(ROOT)}: {fragment}"
        for path in tracked_text_files()
        if path.name != "test_docs.py"
        for fragment in OUTSIDE
        if fragment in path.read_text()
    ]
    assert found == []
