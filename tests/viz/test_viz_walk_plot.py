"""``zmpwalk.viz.walk_plot``: the panels of a walk's figure, leg actuators, atomic PNG."""

import stat

import matplotlib.image
import pytest
from matplotlib.patches import Rectangle

from zmpwalk.errors import InvalidParameter
from zmpwalk.sim.episode import EpisodeResult, run_episode
from zmpwalk.viz.walk_plot import leg_actuators, plot_walk, save_walk_plot
from zmpwalk.walking import WalkSpec


@pytest.fixture(scope="module")
def walk():
    return run_episode(WalkSpec("nao-v5", 0.06, 0.4, duration=3.0))


def test_leg_actuators_of_both_robots():
    v5 = leg_actuators("nao-v5")
    assert [n for _, n in v5["left"]] == ["HipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch",
                                          "LAnklePitch", "LAnkleRoll"]  # shared motor drawn left
    assert len(v5["right"]) == 5
    rc = leg_actuators("nao-rcss3d")
    assert len(rc["left"]) == len(rc["right"]) == 6
    assert all(n.startswith("R") for _, n in rc["right"])


def test_figure_has_the_panels(walk):
    import matplotlib.pyplot as plt

    fig = plot_walk(walk)
    labels = {a.get_ylabel() for a in fig.axes}
    assert {"y [m]", "x [m]", "CoM z [m]", "torso z [m]", "left leg torque [N m]",
            "right leg torque [N m]"} <= labels
    ground = next(a for a in fig.axes if a.get_title() == "ground plane")
    legend = {t.get_text() for t in ground.get_legend().get_texts()}
    assert {"ZMP (plan)", "CoP (measured)", "CoM (plan)", "torso (measured)"} <= legend
    rects = [p for p in ground.patches if isinstance(p, Rectangle)]
    assert len(rects) == 2 * len(walk.record.plan.footsteps)  # real sole + planner support
    torques = next(a for a in fig.axes if a.get_ylabel() == "left leg torque [N m]")
    assert len(torques.lines) == 6
    plt.close(fig)


def test_png_written_atomically(walk, tmp_path):
    path = save_walk_plot(tmp_path / "a" / "walk.png", walk)
    img = matplotlib.image.imread(path)
    assert img.shape[0] > 1000 and img.shape[1] > 800
    assert img[..., :3].std() > 0.05  # not a blank canvas
    assert stat.S_IMODE(path.stat().st_mode) == 0o644
    assert [p.name for p in path.parent.iterdir()] == ["walk.png"]


def test_failed_episode_cannot_be_plotted():
    bad = EpisodeResult(WalkSpec("nao-v5", 0.1, 0.4), "infeasible", "no")
    with pytest.raises(InvalidParameter, match=r"^cannot plot an episode with status 'infeasible' "
                       r"and no record; expected status 'ok' run with record=True$"):
        plot_walk(bad)
