"""Test-session setup: headless rendering before anything imports mujoco."""

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture()
def arena(tmp_path, monkeypatch):
    """A temp working folder holding a folder ``D``, a regular file ``F`` (not JSON) and a FIFO
    ``P``, for the output-path and CLI-contract cases (no test touches a real device node)."""
    (tmp_path / "D").mkdir()
    (tmp_path / "F").write_text("not json\n")
    os.mkfifo(tmp_path / "P")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("ZMPWALK_QUIET", "1")
    return tmp_path
