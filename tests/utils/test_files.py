import json
from pathlib import Path

import pytest

from pipeline.utils.files import FileFormatError, read_json, write_json


def test_write_json_is_atomic_and_leaves_no_temp_files(tmp_path: Path):
    p = write_json(tmp_path / "sub" / "a.json", {"x": [1, 2]})
    assert json.loads(p.read_text()) == {"x": [1, 2]}
    assert sorted(q.name for q in p.parent.iterdir()) == ["a.json"]


def test_failed_write_keeps_the_old_file(tmp_path: Path):
    p = write_json(tmp_path / "a.json", {"v": 1})
    with pytest.raises(ValueError):
        write_json(p, {"v": float("nan")})  # NaN is not valid JSON: refused
    assert json.loads(p.read_text()) == {"v": 1}
    assert sorted(q.name for q in tmp_path.iterdir()) == ["a.json"]


def test_read_json_names_the_path(tmp_path: Path):
    with pytest.raises(FileFormatError, match="not found: .*missing.json"):
        read_json(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"a": 1,')
    with pytest.raises(FileFormatError, match=r"bad.json is not valid JSON"):
        read_json(bad)


def test_atomic_writes_take_the_users_umask(tmp_path):
    """mkstemp makes 0600 files: a finished artifact has the mode open() gives it."""
    import os
    import stat

    from pipeline.utils.files import FILE_MODE, write_json, write_text

    mask = os.umask(0)
    os.umask(mask)
    assert FILE_MODE == 0o666 & ~mask
    for p in (write_json(tmp_path / "a.json", {"x": 1}), write_text(tmp_path / "b.txt", "x")):
        plain = tmp_path / ("plain_" + p.name)
        plain.write_text("x")
        assert stat.S_IMODE(p.stat().st_mode) == stat.S_IMODE(plain.stat().st_mode)
