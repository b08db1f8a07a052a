"""Figures of zmpwalk results (matplotlib with the Agg backend; never imports MuJoCo)."""

from zmpwalk.viz.walk_plot import plot_walk, save_walk_plot

__all__ = ["plot_walk", "save_walk_plot"]
