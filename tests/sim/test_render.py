"""Drawings and animations: they draw what they are given and embed as JavaScript HTML."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from ilcourse.sim import COURSES
from ilcourse.sim.render import (
    animate_cartpole,
    animate_golf,
    animate_rounds,
    course_image,
    draw_cartpole,
    draw_course,
    to_offline_html,
)


def test_draw_course_puts_paths_on_the_course():
    fig, ax = plt.subplots()
    path = np.array([[1.0, 1.0], [2.0, 2.0], [3.0, 2.5]])
    draw_course(ax, "course A", paths=[path], ball=path[-1])
    lines = [l for l in ax.lines if np.array_equal(l.get_xydata(), path)]
    assert len(lines) == 1
    assert ax.get_xlim()[1] > 10.0 and ax.get_title() == "course A"
    plt.close(fig)


def test_course_image_colours():
    img = course_image("course A")
    c = COURSES["course A"]
    # Pixel at the centre of the pond is water-blue, at the tee green.
    ppm = 40
    m = 0.1

    def px(x, y):
        return img[int((c.height + m - y) * ppm), int((x + m) * ppm)]

    assert tuple(px(5.25, 4.75)) == (91, 155, 213)
    assert tuple(px(*c.tee)) == (123, 191, 106)


def test_animations_embed_as_jshtml():
    states = np.zeros((20, 4))
    states[:, 2] = np.linspace(0, 0.2, 20)
    html = to_offline_html(animate_cartpole(states, every=5))
    assert "<script" in html and html.count("data:image/png") == 4
    assert "https://" not in html and "&#x25B6;" in html  # no CDN font; the play button is labelled
    paths = [np.array([[1.5, 1.5], [3.0, 3.0], [4.0, 3.5]]), np.array([[4.0, 3.5], [5.0, 5.0]])]
    anim = animate_golf("course A", paths, frames_per_stroke=3)
    assert anim.to_jshtml().count("data:image/png") == 5  # 3 frames + 2 (a 2-point stroke)
    both = animate_rounds(
        [("course A", paths), ("practice", [np.array([[1.0, 2.5], [6.5, 2.5]])])],
        frames_per_stroke=3,
    )
    assert both.to_jshtml().count("data:image/png") == 5  # the longer round sets the length
    with pytest.raises(ValueError, match="shape"):
        animate_cartpole(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="empty"):
        animate_rounds([])


def test_draw_cartpole_places_the_pole():
    fig, ax = plt.subplots()
    _, pole = draw_cartpole(ax, [1.0, 0.0, 0.3, 0.0])
    x, y = pole.get_data()
    assert x[0] == 1.0 and np.isclose(x[1], 1.0 + np.sin(0.3)) and np.isclose(y[1], np.cos(0.3))
    plt.close(fig)


def _frame_size(anim):
    """The pixel size ``(width, height)`` of an animation's frames."""
    fig = anim._fig
    return tuple(int(round(v)) for v in fig.get_size_inches() * fig.dpi)


def test_animations_are_sized_for_the_column():
    # The book's column is about 780 px: big enough to read, small enough not to be scaled.
    states = np.zeros((10, 4))
    width, height = _frame_size(animate_cartpole(states))
    assert 700 <= width <= 780 and 3 * height == width
    paths = [np.array([[1.5, 1.5], [3.0, 3.0]])]
    rounds = [
        (name, paths if name != "practice" else [np.array([[1.0, 2.5], [2.0, 2.5]])])
        for name in COURSES
    ]
    anim = animate_rounds(rounds)
    width, height = _frame_size(anim)
    assert 700 <= width <= 780 and height > width / 2
    # five rounds in rows of three: two rows, and the unused sixth panel removed
    assert len(anim._fig.axes) == len(COURSES) == 5
    rows = [ax.get_subplotspec().rowspan.start for ax in anim._fig.axes]
    assert rows == [0, 0, 0, 1, 1]
    one_row = animate_rounds(rounds[:2], ncols=3)
    assert len(one_row._fig.axes) == 2 and _frame_size(one_row)[0] < width
    assert _frame_size(animate_golf("course A", paths, size=5.0, dpi=100))[0] == 500


def test_animation_sizes_are_validated():
    with pytest.raises(ValueError, match="width"):
        animate_cartpole(np.zeros((3, 4)), width=0)
    with pytest.raises(ValueError, match="every"):
        animate_cartpole(np.zeros((3, 4)), every=0)
    with pytest.raises(ValueError, match="ncols"):
        animate_rounds([("course A", [np.array([[1.5, 1.5], [3.0, 3.0]])])], ncols=0)
    with pytest.raises(ValueError, match="size"):
        animate_golf("course A", [np.array([[1.5, 1.5], [3.0, 3.0]])], size=-1.0)
