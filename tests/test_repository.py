"""The repository stands alone: a clone anywhere works, nothing reads a folder beside it."""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# spelled in two pieces so that this file does not name it itself
OUTSIDE = ("..", "/shared")


def _tracked() -> list[Path]:
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                             check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: the tracked files cannot be listed")
    return [ROOT / p for p in out.decode().split("\0") if p]


def test_no_tracked_file_names_the_folder_beside_the_repository():
    needle = "".join(OUTSIDE).encode()
    hits = []
    for p in _tracked():
        if p.is_file() and p.stat().st_size < 5_000_000:
            data = p.read_bytes()
            if needle in data:
                line = data[: data.index(needle)].count(b"\n") + 1
                hits.append(f"{p.relative_to(ROOT)}:{line}")
    assert not hits, f"tracked files read {needle.decode()} (a clone has no such folder): {hits}"


def test_built_in_scans_ship_with_their_licences():
    objects = ROOT / "assets" / "objects"
    readme = (objects / "README.md").read_text()
    for f in sorted(objects.rglob("*")):
        if f.is_file() and f.name != "README.md" and f.suffix != ".png":
            assert f.relative_to(objects).as_posix() in readme, f"{f} has no licence row"
    assert "Apache-2.0" in readme and "CC BY-NC-SA 4.0" in readme
