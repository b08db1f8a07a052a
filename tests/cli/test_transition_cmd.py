"""``zmpwalk transition``: JSON document, figure, one-line errors with exit code 2."""

import json

import pytest

from zmpwalk.cli.main import main

BASE = ["transition", "--robot", "nao-v5"]
OK = ["--from", "0.06,0.8", "--to", "0.10,0.6"]


def test_json_and_plot(tmp_path, capsys):
    png = tmp_path / "fig" / "t.png"
    rc = main([*BASE, *OK, "--at", "2.5", "--duration", "6", "--trials", "1", "--json",
               "--plot", str(png)])
    assert rc == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["trials"] == 1
    for m in ("abrupt", "latched", "cpg"):
        s = doc["methods"][m]
        assert {"falls", "peak_zdd", "mean_sum_tau2", "mean_time_to_fall_s", "outcomes"} <= set(s)
    assert doc["methods"]["cpg"]["peak_zdd"] < doc["methods"]["abrupt"]["peak_zdd"]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in png.parent.iterdir()] == ["t.png"]


def test_table_is_used(tmp_path, capsys):
    table = tmp_path / "t.json"
    table.write_text(json.dumps({"0.06,0.8": [0.265, 0, -0.002, 0, 0]}))
    rc = main([*BASE, *OK, "--at", "2.5", "--duration", "6", "--trials", "1", "--json",
               "--table", str(table)])
    assert rc == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["from"]["height_source"] == "table" and doc["from"]["height"][0] == 0.265
    assert doc["to"]["height_source"] == "default"


@pytest.mark.parametrize("args,message", [
    (["--from", "0.1", "--to", "0.1,0.6", "--at", "4"],
     "argument --from: '0.1' has 1 comma-separated values; expected L,T (step length [m], "
     "step period [s])"),
    (["--from", "nan,0.8", "--to", "0.1,0.6", "--at", "4"], "argument --from: 'nan' is not finite"),
    (["--from", "0.06,0.8", "--to", "0.5,0.4", "--at", "4"],
     "argument --to: step length 0.5 m in '0.5,0.4' is out of range; expected 0..0.3 m"),
    (["--from", "0.06,0.8", "--to", "0.1,0.1", "--at", "4"],
     "argument --to: step period 0.1 s in '0.1,0.1' is out of range; expected 0.2..2 s"),
    ([*OK, "--at", "nan"], "argument --at: 'nan' is not finite"),
    ([*OK, "--at", "9.5"],
     "at = 9.5 s is outside the walk; expected 1.4 < at <= 6.8 s (a step of each speed around "
     "the change, 2 after it, switch jitter +-0.1 s)"),
    ([*OK, "--at", "1.3"], "at = 1.3 s is outside the walk; expected 1.4 < at <= 6.8 s"),
    ([*OK, "--at", "4", "--trials", "0"],
     "argument --trials: trials = 0 is out of range; expected 1 <= trials <= 1000"),
    ([*OK, "--at", "4", "--trials", "two"], "argument --trials: 'two' is not an integer"),
    ([*OK, "--at", "2.5", "--duration", "4"],
     "duration = 4 s is too short for a change from (0.06, 0.8) to (0.1, 0.6); expected room "
     "for a step of each speed"),
    ([*OK, "--at", "4", "--table", "/nonexistent/t.json"], "argument --table: '/nonexistent/t.json': No such file or directory; expected an "
     "existing file"),
    # a speed no fixed height can walk: the plan cannot be built at all (0.18 m steps are
    # plannable since the swing presets; 0.22 m is beyond the stretched leg)
    (["--from", "0.06,0.8", "--to", "0.22,0.4", "--at", "4"],
     "left foot target is out of reach by 3.284 mm"),
])
def test_bad_input_exits_2_with_one_line(capsys, args, message):
    rc = main([*BASE, *args])
    err = capsys.readouterr().err
    assert rc == 2
    assert err.startswith(f"zmpwalk: error: {message}")
    assert err.count("\n") == 1
