"""The code a run used: the git commit of the checkout and whether it has local changes."""

from __future__ import annotations

import subprocess
from collections.abc import Collection
from pathlib import Path
from typing import Any


def code_version(repo: Path, ignored: Collection[str] = ()) -> dict[str, Any]:
    """``{commit, dirty, dirty_paths}`` of the git checkout at ``repo``: the modified tracked
    files except ``ignored`` (repository-relative paths of generated files); ``commit``
    ``unknown`` and ``dirty`` None without git."""
    try:
        commit = subprocess.run(["git", "-C", str(repo), "rev-parse", "HEAD"], check=True,
                                capture_output=True, text=True).stdout.strip()
        st = subprocess.run(["git", "-C", str(repo), "status", "--porcelain",
                             "--untracked-files=no"], check=True, capture_output=True,
                            text=True).stdout.splitlines()
    except (OSError, subprocess.CalledProcessError):
        return {"commit": "unknown", "dirty": None, "dirty_paths": []}
    paths = [ln[3:] for ln in st if ln[3:] not in ignored]
    return {"commit": commit, "dirty": bool(paths), "dirty_paths": paths}
