"""Planar convex hulls and the signed distance of a point to a convex polygon.

One implementation for the two places that need them: the support polygon of the feet
(:func:`zmpwalk.gait.zmp.support_polygon`) and the region of speeds a learned-height model
supports (:class:`zmpwalk.generalize.region.SupportRegion`, in grid units).
"""

from __future__ import annotations

import numpy as np


def convex_hull_indices(points, tol: float = 0.0) -> np.ndarray:
    """Indices of the counter-clockwise convex hull of 2-D ``points (N, 2)`` (Andrew's monotone
    chain, starting at the lowest x, then lowest y). A point within ``tol`` (cross product, in
    squared units of the points) of the line through its neighbours is not a corner."""
    P = np.asarray(points, float)
    order = sorted(range(len(P)), key=lambda i: (P[i, 0], P[i, 1]))

    def cross(o, a, b):
        return (P[a, 0] - P[o, 0]) * (P[b, 1] - P[o, 1]) - (P[a, 1] - P[o, 1]) * (P[b, 0] - P[o, 0])

    lower: list[int] = []
    for i in order:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], i) <= tol:
            lower.pop()
        lower.append(i)
    upper: list[int] = []
    for i in reversed(order):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], i) <= tol:
            upper.pop()
        upper.append(i)
    return np.array(lower[:-1] + upper[:-1], int)


def convex_hull(points) -> np.ndarray:
    """Counter-clockwise convex hull ``(k, 2)`` of 2-D points (fewer than 3 distinct points:
    those points, sorted)."""
    pts = np.unique(np.asarray(points, float), axis=0)
    if len(pts) < 3:
        return pts
    return pts[convex_hull_indices(pts)]


def polygon_margin(polygon: np.ndarray, point) -> float:
    """Signed distance from ``point`` to the edges of a CCW convex ``polygon (k, 2)`` (> 0 inside),
    in the units of the points."""
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    edge = b - a
    normal = np.stack([edge[:, 1], -edge[:, 0]], axis=1)  # outward for CCW
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    return float(np.min(np.einsum("ij,ij->i", a - np.asarray(point, float), normal)))
