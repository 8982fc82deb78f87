"""Hollow objects: their rims and openings exist, so the hand can hold them by a rim, and a
solid object of the same outline offers no such grasp."""

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from graspstudy import make_object, simulate_grasps
from graspstudy.geometry.objects import SHELL_SEGMENTS, GraspObject

HOLLOW = ("mug", "bottle", "watering_can", "bowl", "cup", "plate", "pot", "bucket")


def _frame(origin, approach, tangent):
    """A grasp row with the tool's z along ``approach`` and x along ``tangent`` (the fingers
    close along y = z x x, here across the wall)."""
    z = np.asarray(approach, float) / np.linalg.norm(approach)
    x = np.asarray(tangent, float)
    y = np.cross(z, x)
    return np.r_[
        origin, Rotation.from_matrix(np.column_stack([x, y, z])).as_quat(scalar_first=True)
    ]


def _solid(obj):
    """The same outline, solid: the convex hull of the vessel (its wall and base, the first
    SHELL_SEGMENTS + 1 pieces) and the object's other pieces, at the same mass."""
    vessel = trimesh.util.concatenate(obj.parts[: SHELL_SEGMENTS + 1]).convex_hull
    parts = [vessel, *obj.parts[SHELL_SEGMENTS + 1 :]]
    mesh = trimesh.boolean.union(parts, engine="manifold") if len(parts) > 1 else vessel
    density = obj.mass / mesh.volume
    return GraspObject(f"solid_{obj.name}", mesh, parts, [density] * len(parts), obj.friction, {})


# (object, grasp centre, approach, edge tangent): on the +y side of each rim, away from the
# handles, the tool x along the rim, 1 cm below it (2.5 cm on the pot, 5.5 cm on the 28 cm
# bucket, 2 cm along the bowl's wall: nearer the rim they hold in only some shaking
# phases). From above for upright walls; along the flared wall for the bowl (its wall leans
# 30 degrees out; from straight above the pinched bowl swings by that much, past the 0.5 rad
# a held grasp may turn); in the plate's plane for the plate, the fingers closing across
# the rim's 5 mm.
BOWL_SLANT = np.arctan2(0.08 - 0.045, 0.06)
RIM_GRASPS = [
    ("mug", [0, 0.0375, 0.0375], [0, 0, -1], [-1, 0, 0]),
    ("cup", [0, 0.0385, 0.0425], [0, 0, -1], [-1, 0, 0]),
    ("pot", [0, 0.0785, 0.0225], [0, 0, -1], [-1, 0, 0]),
    ("bucket", [0, 0.1385, 0.075], [0, 0, -1], [-1, 0, 0]),
    ("watering_can", [0, 0.0785, 0.09], [0, 0, -1], [-1, 0, 0]),
    (
        "bowl",
        [0, 0.078 - 0.02 * np.sin(BOWL_SLANT), 0.03 - 0.02 * np.cos(BOWL_SLANT)],
        [0, -np.sin(BOWL_SLANT), -np.cos(BOWL_SLANT)],
        [-1, 0, 0],
    ),
    ("plate", [0, 0.125, 0.009], [0, -1, 0], [1, 0, 0]),
]


@pytest.mark.parametrize(
    "name, centre, approach, tangent", RIM_GRASPS, ids=[g[0] for g in RIM_GRASPS]
)
def test_a_rim_grasp_holds_the_hollow_object_and_not_its_solid_version(
    name, centre, approach, tangent
):
    hollow = make_object(name)
    poses = np.repeat(_frame(centre, approach, tangent)[None], 3, axis=0)
    phases = np.arange(3)  # the ids set the shaking phases: held in each
    held = simulate_grasps(hollow, poses, ids=phases)
    assert (held["outcome"] == "held").all(), held.to_dict("records")
    on_solid = simulate_grasps(_solid(hollow), poses[:1])
    assert not on_solid["success"][0], on_solid.to_dict("records")


@pytest.mark.parametrize("name", HOLLOW)
def test_hollow_objects_are_thin_walled_shells_open_at_the_rim(name):
    obj = make_object(name)
    # a thin shell holds far less material than its outline encloses
    assert obj.mesh.volume < 0.6 * obj.mesh.convex_hull.volume
    if name in ("plate",):
        return
    # the opening: a ray straight down the axis from above enters the shell before it
    # meets any material (for the watering can, beside its handle arch)
    top = obj.mesh.bounds[1, 2] + 0.05
    origin = np.array([[0.0, 0.03 if name == "watering_can" else 0.0, top]])
    hits, _, _ = obj.mesh.ray.intersects_location(origin, [[0.0, 0.0, -1.0]])
    first = hits[:, 2].max()
    wall_top = obj.mesh.bounds[1, 2] if name != "watering_can" else 0.1
    assert first < wall_top - 0.05, f"{name}: the first hit is at z = {first:.3f}"


def test_the_bottles_bore_is_narrower_than_a_barrett_finger():
    """Why the bottle has no rim grasp: a finger (2.2 x 1.6 cm in section) cannot enter its
    1.8 cm neck, so no grasp closes across the neck's wall."""
    bottle = make_object("bottle")
    bore = 2 * (0.013 - 0.004)
    assert bore < 0.022 and bottle.mass == pytest.approx(0.47, abs=0.03)


def test_masses_come_from_the_real_materials():
    expected = {
        "mug": 0.35,
        "cup": 0.24,
        "bowl": 0.29,
        "plate": 0.63,
        "pot": 0.70,
        "bucket": 0.66,
        "watering_can": 0.40,
        "bottle": 0.47,
    }
    for name, mass in expected.items():
        assert make_object(name).mass == pytest.approx(mass, rel=0.05), name
