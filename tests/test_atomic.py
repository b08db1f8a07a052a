"""Atomic writes: complete or absent, never partial; readable mode; temp files cleaned up."""

import os
import stat

import pytest

from zmpwalk.atomic import atomic_path, atomic_write_text


def test_write_replaces_and_sets_mode(tmp_path):
    p = tmp_path / "sub" / "r.json"
    atomic_write_text(p, "one")
    atomic_write_text(p, "two")
    assert p.read_text() == "two"
    assert stat.S_IMODE(os.stat(p).st_mode) == 0o644
    assert os.listdir(p.parent) == ["r.json"]


def test_failure_leaves_the_old_file_and_no_temp(tmp_path):
    p = tmp_path / "r.txt"
    p.write_text("old")
    with pytest.raises(RuntimeError), atomic_path(p, ".txt") as tmp:
        with open(tmp, "w") as f:
            f.write("half")
        raise RuntimeError("killed mid-write")
    assert p.read_text() == "old"
    assert os.listdir(tmp_path) == ["r.txt"]
