"""``zmpwalk plan``: CSV content, atomic writes, plot, one-line errors."""

import subprocess
import sys

import numpy as np
import pytest

from zmpwalk.cli.main import main

REQUIRED = "t,zmp_x,zmp_y,com_x,com_y,com_z,left_x,left_y,left_z,right_x,right_y,right_z".split(",")


def test_plan_writes_csv_and_plot(tmp_path, capsys):
    out, png = tmp_path / "sub" / "plan.csv", tmp_path / "plan.png"
    rc = main(["plan", "--step-length", "0.1", "--step-period", "0.4", "--duration", "5",
               "--height", "0.26,0,0.005,0,0", "--out", str(out), "--plot", str(png)])
    assert rc == 0
    header = out.read_text().splitlines()[0].split(",")
    assert set(REQUIRED) <= set(header)
    data = np.loadtxt(out, delimiter=",", skiprows=1)
    col = {name: data[:, i] for i, name in enumerate(header)}
    assert data.shape[0] == 1001  # 0 .. 5 s at 5 ms
    np.testing.assert_allclose(np.diff(col["t"]), 0.005, atol=1e-9)
    assert 0.2549 < col["com_z"].min() and col["com_z"].max() < 0.2651
    assert col["left_z"].max() == pytest.approx(0.02, abs=1e-6)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["plan.csv", "plan.png", "sub"]
    assert "planned" in capsys.readouterr().out


def test_default_height_is_fixed(tmp_path):
    out = tmp_path / "plan.csv"
    assert main(["plan", "--step-length", "0.06", "--step-period", "0.8", "--out", str(out)]) == 0
    data = np.loadtxt(out, delimiter=",", skiprows=1)
    np.testing.assert_array_equal(data[:, 5], 0.26)


@pytest.mark.parametrize(
    "args,message",
    [
        (["--step-length", "0.5", "--step-period", "0.4"],
         "step_length = 0.5 m is out of range; expected 0 <= step_length <= 0.3"),
        (["--step-length", "nan", "--step-period", "0.4"],
         "argument --step-length: 'nan' is not finite"),
        (["--step-length", "0.1", "--step-period", "0.4", "--height", "0.26,0,0"],
         "argument --height: '0.26,0,0' has 3 comma-separated values; expected 5"),
        (["--step-length", "0.1", "--step-period", "0.4", "--height=-0.2,0,0,0,0"],
         "C = -0.2 m is infeasible; expected a CoM height C > 0"),
        (["--step-length", "0.1", "--step-period", "0.4", "--duration", "1"],
         "duration = 1 s leaves no room for a step; a walk of one 0.4 s step needs at least 2.82 s"),
        (["--step-length", "0.1"],
         "the following arguments are required: --step-period"),
    ],
)
def test_bad_flags_exit_2_with_one_line(tmp_path, capsys, args, message):
    out = tmp_path / "plan.csv"
    rc = main(["plan", *args, "--out", str(out)])
    err = capsys.readouterr().err
    assert rc == 2
    assert err == f"zmpwalk: error: {message}\n"
    assert not out.exists()


def test_infeasible_height_from_console_has_no_traceback(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "zmpwalk.cli.main", "plan", "--step-length", "0.1",
         "--step-period", "0.4", "--height", "0.3,0,0.11,0,0", "--out", str(tmp_path / "p.csv")],
        capture_output=True, text=True,
    )
    assert proc.returncode == 2
    assert proc.stderr.startswith("zmpwalk: error: g + zdd = ")
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
