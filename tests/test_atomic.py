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


def test_special_targets_are_refused_and_kept(tmp_path):
    from zmpwalk.errors import OutputPathError

    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)  # a FIFO in a temp folder stands for every special file (no device nodes)
    with pytest.raises(OutputPathError, match=r"^output '.*pipe' is a named pipe; expected a "
                                              r"regular file or a new path$"):
        atomic_write_text(fifo, "x")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    (tmp_path / "d").mkdir()
    with pytest.raises(OutputPathError, match="is a folder"):
        atomic_write_text(tmp_path / "d", "x")
    (tmp_path / "f").write_text("file")
    with pytest.raises(OutputPathError, match="a parent is a file"):
        atomic_write_text(tmp_path / "f" / "x", "x")
    assert sorted(os.listdir(tmp_path)) == ["d", "f", "pipe"]


def test_a_symlink_is_followed_and_kept(tmp_path):
    (tmp_path / "real.txt").write_text("old")
    os.symlink("real.txt", tmp_path / "link.txt")
    atomic_write_text(tmp_path / "link.txt", "new")
    assert os.path.islink(tmp_path / "link.txt") and (tmp_path / "real.txt").read_text() == "new"


def test_long_names_fit_the_temp_name(tmp_path):
    name = "n" * 250 + ".txt"  # the temp name used to be '.' + name + random + suffix > 255
    atomic_write_text(tmp_path / name, "x")
    assert os.listdir(tmp_path) == [name]


def test_write_errors_name_the_target(tmp_path):
    import errno

    with pytest.raises(OSError) as info, atomic_path(tmp_path / "r.csv", ".csv"):
        raise OSError(errno.ENOSPC, "No space left on device")
    assert info.value.filename == str(tmp_path / "r.csv") and info.value.errno == errno.ENOSPC
    assert os.listdir(tmp_path) == []


def test_a_group_writes_all_or_nothing(tmp_path):
    from zmpwalk.atomic import atomic_group

    (tmp_path / "b.png").write_text("old plot")
    with pytest.raises(RuntimeError), atomic_group() as g:
        open(g.path(tmp_path / "a.csv", ".csv"), "w").write("csv")
        open(g.path(tmp_path / "b.png", ".png"), "w").write("half")
        raise RuntimeError("plot failed")
    assert sorted(os.listdir(tmp_path)) == ["b.png"] and (tmp_path / "b.png").read_text() == "old plot"
    with atomic_group() as g:
        open(g.path(tmp_path / "a.csv", ".csv"), "w").write("csv")
        open(g.path(tmp_path / "b.png", ".png"), "w").write("plot")
    assert (tmp_path / "a.csv").read_text() == "csv" and (tmp_path / "b.png").read_text() == "plot"
    assert sorted(os.listdir(tmp_path)) == ["a.csv", "b.png"]
