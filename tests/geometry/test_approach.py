"""Approach classes from the object's shape: pinches across thin walls, top, side, bottom."""

import numpy as np
from scipy.spatial.transform import Rotation

from graspstudy import make_object
from graspstudy.geometry.approach import approach_class, closing_span, closing_thickness


def _pose(position, euler):
    return np.array([*position, *Rotation.from_euler("xyz", euler).as_quat(scalar_first=True)])


def test_the_chord_along_the_closing_axis_is_the_wall_the_fingers_close_across():
    slab = make_object("box", extents=(0.2, 0.008, 0.2))  # an 8 mm wall across y
    block = make_object("box", extents=(0.2, 0.08, 0.2))
    down_on_the_rim = _pose([0, 0, 0.1], [np.pi, 0, 0])  # +z down, closing along y
    assert abs(closing_thickness(slab.mesh, [down_on_the_rim])[0] - 0.008) < 1e-6
    assert abs(closing_thickness(block.mesh, [down_on_the_rim])[0] - 0.08) < 1e-6
    assert approach_class(slab.mesh, [down_on_the_rim])[0] == "pinch"
    assert approach_class(block.mesh, [down_on_the_rim])[0] == "top"
    far = _pose([1.0, 0, 0], [0, 0, 0])
    assert np.isinf(closing_thickness(block.mesh, [far])[0])


def test_the_closing_span_is_the_widest_chord_over_the_pads_area():
    """A rod 6 mm thick beside the grasp centre (7 mm off along the fingers' width): the one
    probe line passes beside it (no chord), the pads' grid meets it."""
    rod = make_object("box", extents=(0.006, 0.03, 0.2))
    beside = _pose([-0.007, 0, 0.1], [np.pi, 0, 0])  # +z down, closing along y, x along x
    assert np.isinf(closing_thickness(rod.mesh, [beside])[0])
    assert abs(closing_span(rod.mesh, [beside])[0] - 0.03) < 1e-6
    far = _pose([1.0, 0, 0], [0, 0, 0])
    assert np.isinf(closing_span(rod.mesh, [far])[0])
    # a slab 2 cm thick: every line that meets it has its thickness
    slab = make_object("box", extents=(0.2, 0.02, 0.2))
    assert abs(closing_span(slab.mesh, [_pose([0, 0, 0.1], [np.pi, 0, 0])])[0] - 0.02) < 1e-6


def test_the_approach_direction_classes_a_grasp_on_a_thick_object():
    block = make_object("box", extents=(0.1, 0.1, 0.1))
    poses = [
        _pose([0, 0, 0.05], [np.pi, 0, 0]),  # from above: +z down
        _pose([0, 0, -0.05], [0, 0, 0]),  # from below: +z up
        _pose([0.05, 0, 0], [0, -np.pi / 2, 0]),  # from the side: +z along -x
    ]
    assert list(approach_class(block.mesh, poses)) == ["top", "bottom", "side"]
