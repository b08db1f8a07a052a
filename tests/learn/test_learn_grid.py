"""Scenario keys: the grid's file names, and no collision for speeds off the grid."""

from zmpwalk.learn.grid import Scenario, paper_grid


def test_grid_keys_are_the_checkpoint_names():
    keys = [s.key for s in paper_grid("nao-v5")]
    assert keys[0] == "nao-v5_L0.06_T0.4" and keys[-1] == "nao-v5_L0.18_T0.8"
    assert len(set(keys)) == 12


def test_off_grid_speeds_are_not_rounded_onto_grid_names():
    assert Scenario("nao-v5", 0.07, 0.65).key == "nao-v5_L0.07_T0.65"
    assert Scenario("nao-v5", 0.065, 0.7).key == "nao-v5_L0.065_T0.7"
    assert Scenario("nao-v5", 0.07, 0.65).key != Scenario("nao-v5", 0.07, 0.7).key
