"""Progress bars: on stderr only, when asked or when stderr is a terminal, never when quiet."""

from zmpwalk import progress


def test_bar_draws_on_stderr_when_enabled(capsys):
    with progress.bar(3, desc="trials", unit="trial", flag=True) as bar:
        bar.set_description("trials: simulate")
        bar.update(3)
    out, err = capsys.readouterr()
    assert out == "" and "trials: simulate" in err and "/3 " in err


def test_quiet_and_no_terminal_draw_nothing(capsys, monkeypatch):
    assert progress.enabled(None) is False  # pytest's stderr is no terminal
    monkeypatch.setattr(progress.sys.stderr, "isatty", lambda: True, raising=False)
    monkeypatch.setenv("ZMPWALK_QUIET", "1")
    assert progress.enabled(None) is False
    monkeypatch.delenv("ZMPWALK_QUIET")
    monkeypatch.setattr(progress, "QUIET", True)
    assert progress.enabled(None) is False
    with progress.bar(2, flag=None) as bar:
        bar.update(2)
    assert capsys.readouterr() == ("", "")
