"""Heights of the two speeds: learned-table parsing and the documented default."""

import json

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.transition.heights import (
    DEFAULT_B2,
    default_height,
    load_table,
    parse_table,
    speed_height,
)
from zmpwalk.walking import fixed_height


def test_table_lookup_and_default(tmp_path):
    path = tmp_path / "t.json"
    path.write_text(json.dumps({"0.1,0.8": [0.25, 0.001, -0.004, 0.0, 0.002]}))
    table, origin = load_table(path, "nao-v5")
    assert origin == str(path)
    vec, src = speed_height("nao-v5", 0.10, 0.8, table)
    assert src == "table" and vec.tolist() == [0.25, 0.001, -0.004, 0.0, 0.002]
    vec, src = speed_height("nao-v5", 0.06, 0.8, table)
    assert src == "default"
    # default: the fixed-height rule's C for that speed plus b2 only
    np.testing.assert_array_equal(vec, [fixed_height("nao-v5", 0.06, 0.8), 0, DEFAULT_B2, 0, 0])
    np.testing.assert_array_equal(default_height("nao-v5", 0.06, 0.8), vec)


def test_wrapped_table_is_accepted():
    assert parse_table({"table": {"0.06, 0.6": [0.27, 0, 0, 0, 0]}}) == {
        (0.06, 0.6): (0.27, 0.0, 0.0, 0.0, 0.0)}


@pytest.mark.parametrize("doc,message", [
    ([1, 2], "t.json is a list; expected a JSON object"),
    ({"0.1": [0.25, 0, 0, 0, 0]}, "table key '0.1' is not 'L,T'"),
    ({"0.1,0.8": [0.25, 0, 0]}, "t.json['0.1,0.8'] = [0.25, 0, 0]; expected 5 finite numbers"),
    ({"0.1,0.8": [0.25, 0, "x", 0, 0]}, "expected 5 finite numbers"),
])
def test_bad_tables_name_the_problem(tmp_path, doc, message):
    path = tmp_path / "t.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(InvalidParameter, match=None) as info:
        load_table(path, "nao-v5")
    assert message in str(info.value)
