"""``ilcourse.plot.cell_labels``: every label contrasts with the colour of its cell."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402

from ilcourse import plot  # noqa: E402


def contrast(a, b):
    """WCAG 2 contrast ratio of two colours, computed from the definition."""

    def lum(colour):
        rgb = np.array(to_rgba(colour)[:3])
        lin = np.array([x / 12.92 if x <= 0.04045 else ((x + 0.055) / 1.055) ** 2.4 for x in rgb])
        return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]

    hi, lo = sorted([lum(a), lum(b)], reverse=True)
    return (hi + 0.05) / (lo + 0.05)


@pytest.mark.parametrize("cmap", ["RdBu", "viridis", "magma", "Greys", "coolwarm"])
def test_every_label_contrasts_with_its_cell(cmap):
    values = np.random.default_rng(0).uniform(-1, 1, size=(6, 7))
    fig, ax = plt.subplots()
    image = ax.imshow(values, cmap=cmap, vmin=-1, vmax=1)
    texts = plot.cell_labels(ax, image)
    assert len(texts) == values.size
    for text, v in zip(texts, values.flat):
        cell = image.cmap(image.norm(v))
        # black or white always reaches sqrt(21) ~ 4.58 against one of them
        assert contrast(text.get_color(), cell) >= 4.5, (cmap, v, text.get_color())
        assert text.get_text() == f"{v:.2f}"
    plt.close(fig)


def test_diverging_centre_gets_dark_text_and_ends_light_text():
    fig, ax = plt.subplots()
    image = ax.imshow(np.array([[-1.0, 0.0, 1.0]]), cmap="RdBu", vmin=-1, vmax=1)
    colours = [t.get_color() for t in plot.cell_labels(ax, image, fmt="{:.0f}")]
    assert colours == ["white", "black", "white"]
    plt.close(fig)


def test_nan_cells_get_no_label_and_positions_follow_rows():
    fig, ax = plt.subplots()
    image = ax.imshow(np.array([[0.0, np.nan], [1.0, 2.0]]))
    texts = plot.cell_labels(ax, image)
    assert [t.get_position() for t in texts] == [(0, 0), (0, 1), (1, 1)]
    plt.close(fig)


def test_refuses_an_rgb_image():
    fig, ax = plt.subplots()
    image = ax.imshow(np.zeros((2, 2, 3)))
    with pytest.raises(ValueError, match="2-D array"):
        plot.cell_labels(ax, image)
    plt.close(fig)
