"""Output paths checked before any work: messages name the path and what is valid; nothing is
left behind by the checks (the writability probe removes its file)."""

import os

import pytest

from zmpwalk.errors import OutputPathError
from zmpwalk.outpaths import check_distinct, check_output_dir, check_output_file


@pytest.fixture()
def here(arena):
    return arena


@pytest.mark.parametrize("path, message", [
    ("", "--out '' is empty; expected a file path"),
    ("D", "--out 'D' is a folder; expected a file path, e.g. 'D/out.txt'"),
    ("D/", "--out 'D/' ends with a folder separator; expected a file path"),
    ("P", "--out 'P' is a named pipe; expected a regular file or a new path"),
    ("F/x.csv", "--out 'F/x.csv': 'F' is a file, not a folder; expected a path whose parents are folders"),
    ("F/a/b/x.csv", "--out 'F/a/b/x.csv': 'F' is a file, not a folder; expected a path whose parents are folders"),
    ("a\x00b", "--out 'a\\x00b' contains a NUL character; expected a path"),
    ("x" * 300, f"--out '{'x' * 300}': the name 'xxxxxxxxxxxxxxxxxxxx'... has 300 bytes; expected at most 255"),
])
def test_bad_output_files(here, path, message):
    with pytest.raises(OutputPathError) as info:
        check_output_file(path, "--out")
    assert str(info.value) == message
    assert sorted(os.listdir(here)) == ["D", "F", "P"] and os.listdir(here / "D") == []


def test_unwritable_folder_is_probed(here):
    with pytest.raises(OutputPathError, match=r"^--plot '/proc/zmpwalk-test/x.png': cannot create a "
                                              r"file in '/proc' \(.*\); expected a writable folder$"):
        check_output_file("/proc/zmpwalk-test/x.png", "--plot")


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write read-only files")
def test_read_only_file(here):
    (here / "ro.csv").write_text("x")
    os.chmod(here / "ro.csv", 0o444)
    with pytest.raises(OutputPathError, match="is read-only"):
        check_output_file("ro.csv", "--out")


def test_good_paths_pass_and_leave_nothing(here):
    assert str(check_output_file("new/deeper/x.csv")) == "new/deeper/x.csv"
    assert str(check_output_file("F")) == "F"  # an existing regular file is overwritten
    assert str(check_output_dir("D", files=("results.json",), dirs=("figures",))) == "D"
    assert str(check_output_dir("new/out")) == "new/out"
    assert sorted(os.listdir(here)) == ["D", "F", "P"] and os.listdir(here / "D") == []


def test_bad_output_dirs(here):
    with pytest.raises(OutputPathError, match=r"^--out 'F' is a file; expected a folder$"):
        check_output_dir("F", "--out")
    with pytest.raises(OutputPathError, match=r"^--out 'P' is a named pipe; expected a folder$"):
        check_output_dir("P", "--out")
    (here / "D" / "figures").write_text("x")
    with pytest.raises(OutputPathError, match=r"figures' is a file; expected a folder$"):
        check_output_dir("D", "--out", dirs=("figures",))


def test_distinct(here):
    check_distinct({"--out": "a.csv", "--plot": "a.png"})
    with pytest.raises(OutputPathError, match=r"^--out and --plot both name 'sub/../a.csv'; "
                                              r"expected different files$"):
        check_distinct({"--out": "a.csv", "--plot": "sub/../a.csv"})
