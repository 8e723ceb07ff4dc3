"""Axis ticks of the figures are labelled in centimetres with the value they stand at: a tick
at 0.025 m reads 2.5, not a rounded 2 or 3."""

import io

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import matgrasp  # noqa: E402
from matgrasp.resources import bundled_objects  # noqa: E402
from matgrasp.viz.figures import _equal_axes, cm_label, medial_axis_figure, new_figure  # noqa: E402


def drawn_ticks(fig):
    """(axis, location in m, label) of every major tick of every 3D axes, after drawing."""
    fig.savefig(io.BytesIO(), format="png", dpi=40)
    out = []
    for ax in fig.axes:
        if ax.name != "3d":
            continue
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            lo, hi = sorted(axis.get_view_interval())
            for loc, text in zip(axis.get_majorticklocs(), axis.get_ticklabels()):
                if lo - 1e-12 <= loc <= hi + 1e-12:
                    out.append((axis.axis_name, float(loc), text.get_text()))
    return out


def test_cm_label_keeps_the_half_centimetre():
    assert [cm_label(v) for v in (-0.025, 0.025)] == ["-2.5", "2.5"]
    assert [cm_label(v) for v in (-0.03, 0.0, -0.0, 1e-18, 0.1, 0.0125)] == ["-3", "0", "0", "0", "10", "1.25"]


def test_ticks_at_plus_minus_25_mm_read_2_5_cm():
    fig = new_figure(4, 4)
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    _equal_axes(ax, np.array([[-0.05, -0.05, -0.05], [0.05, 0.05, 0.05]]))
    ticks = drawn_ticks(fig)
    for name in "xyz":
        labels = {round(loc, 9): text for axis, loc, text in ticks if axis == name}
        assert labels.get(-0.025) == "-2.5" and labels.get(0.025) == "2.5", (name, labels)


def test_every_tick_label_states_where_its_tick_is():
    ma = matgrasp.medial_axis(matgrasp.load_mesh(bundled_objects()["star"]), samples=2000)
    ticks = drawn_ticks(medial_axis_figure(ma))
    assert len(ticks) > 20
    for axis, loc, text in ticks:
        assert text and abs(float(text) / 100 - loc) < 1e-9, (axis, loc, text)
