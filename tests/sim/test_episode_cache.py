"""Per-episode caches (zmpwalk.sim.episode_cache): an entry lives exactly as long as its episode."""

import gc

from zmpwalk.sim.episode_cache import remember


class _Episode:
    pass


def test_an_entry_is_replaced_in_place_and_leaves_with_its_episode():
    cache = {}
    a, b = _Episode(), _Episode()
    assert remember(cache, a, 1) == 1 and remember(cache, b, 2) == 2
    assert remember(cache, a, 3) == 3 and cache == {id(a): 3, id(b): 2}  # replaced, not added
    del a
    gc.collect()
    assert cache == {id(b): 2}  # a's entry left with a (its finalizer registered once)
    del b
    gc.collect()
    assert cache == {}
