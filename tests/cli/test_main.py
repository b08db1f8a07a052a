"""The CLI frame: one-line errors with exit code 2 and no traceback."""

import subprocess
import sys

from zmpwalk.cli.main import main


def test_unknown_command_exits_2_with_one_line(capsys):
    assert main(["no-such-command"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("zmpwalk: error: argument COMMAND: invalid choice: 'no-such-command'")
    assert err.count("\n") == 1


def test_console_entry_point_has_no_traceback():
    proc = subprocess.run(
        [sys.executable, "-m", "zmpwalk.cli.main", "bogus"], capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
