"""Per-episode caches: values derived from a prepared episode, kept while the episode object lives.

Keyed by object id; :func:`remember` registers a ``weakref.finalize`` the first time an episode
enters a cache, so its entry leaves with it and an id is never reused while its entry is there.
"""

from __future__ import annotations

import weakref
from typing import Any


def remember(cache: dict[int, Any], episode: Any, value: Any) -> Any:
    """Store ``value`` for ``episode`` in ``cache`` (replacing an earlier one) and return it."""
    key = id(episode)
    if key not in cache:
        weakref.finalize(episode, cache.pop, key, None)
    cache[key] = value
    return value
