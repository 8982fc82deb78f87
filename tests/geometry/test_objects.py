import numpy as np
import pytest
import trimesh

from graspstudy import load_object, make_object, object_names
from graspstudy.geometry.objects import GraspObject, check_spec

LIBRARY_OBJECTS = [n for n in object_names() if n not in ("box", "cylinder", "sphere")]


def test_library_has_the_papers_objects_and_more():
    assert {"table_tennis_paddle", "watering_can"} <= set(object_names())
    assert len(LIBRARY_OBJECTS) >= 6


@pytest.mark.parametrize("name", object_names())
def test_every_object_is_watertight_with_convex_parts_that_cover_it(name):
    obj = make_object(name)
    assert obj.mesh.is_watertight and obj.mesh.volume > 0
    assert all(part.is_convex and part.is_watertight for part in obj.parts)
    # the mesh is the union of the parts: every surface point lies on some part
    points, _ = trimesh.sample.sample_surface(obj.mesh, 300, seed=0)
    distance = np.min(
        [np.abs(trimesh.proximity.signed_distance(p, points)) for p in obj.parts], axis=0
    )
    assert distance.max() < 1e-6
    assert 0.01 < obj.mass < 3.0  # household objects a hand can lift


def test_paddle_dimensions_match_the_paper():
    paddle = make_object("table_tennis_paddle")
    length, width, thickness = paddle.extents
    assert width == pytest.approx(0.15, abs=1e-3)
    assert thickness == pytest.approx(0.022, abs=1e-3)  # the handle; the blade is 1 cm
    assert length == pytest.approx(0.25, abs=0.01)


def test_primitives_are_centred_with_the_asked_size():
    box = make_object("box", extents=(0.04, 0.05, 0.06))
    np.testing.assert_allclose(box.extents, (0.04, 0.05, 0.06))
    np.testing.assert_allclose(box.mesh.bounds.mean(axis=0), 0, atol=1e-12)
    cylinder = make_object("cylinder", radius=0.02, height=0.1)
    np.testing.assert_allclose(cylinder.extents, (0.04, 0.04, 0.1), atol=1e-3)
    sphere = make_object("sphere", radius=0.03)
    assert sphere.mesh.volume == pytest.approx(4 / 3 * np.pi * 0.03**3, rel=0.02)


def test_density_and_friction_overrides():
    light = make_object("mug", density=100.0, friction=1.2)
    heavy = make_object("mug", density=200.0)
    assert heavy.mass == pytest.approx(2 * light.mass)
    assert light.friction == 1.2
    hammer = make_object("hammer", density=1000.0)  # one density for all its materials
    assert hammer.densities == [1000.0, 1000.0]
    assert hammer.mass == pytest.approx(hammer.mesh.volume * 1000.0, rel=1e-6)


def test_overlapping_parts_are_counted_once_in_the_mass():
    bowl = make_object("bowl")
    assert bowl.mass == pytest.approx(bowl.mesh.volume * bowl.densities[0], rel=1e-6)


def test_deterministic_and_roundtrip(tmp_path):
    a, b = make_object("watering_can"), make_object("watering_can")
    np.testing.assert_array_equal(a.mesh.vertices, b.mesh.vertices)
    a.save(tmp_path / "can")
    loaded = GraspObject.load(tmp_path / "can")
    assert loaded.mass == pytest.approx(a.mass, rel=1e-6)
    assert len(loaded.parts) == len(a.parts) and loaded.mesh.is_watertight


def test_unknown_object_and_parameter_are_refused():
    with pytest.raises(ValueError, match="unknown object 'teapot'"):
        make_object("teapot")
    with pytest.raises(ValueError, match="objects.small.extent: not a parameter of box"):
        check_spec("small", {"type": "box", "extent": [1, 1, 1]})
    with pytest.raises(ValueError, match="density: must be a positive number, got -1"):
        make_object("box", density=-1)


@pytest.mark.parametrize(
    "name, params, message",
    [
        ("box", {"extents": [-0.1, 0.1, 0.1]}, "extents: must be three positive lengths"),
        ("box", {"extents": [0.1, 0.1]}, "extents: must be three positive lengths"),
        ("cylinder", {"radius": 0}, "radius: must be a positive number, got 0"),
        ("sphere", {"radius": float("nan")}, "radius: must be a positive number"),
        ("mug", {"height": "tall"}, "height: must be a positive number"),
        ("bowl", {"segments": 2}, "segments: must be an integer of at least 3"),
        ("bowl", {"base_radius": 0.1}, "base_radius: 0.1 must be < radius"),
        ("bottle", {"neck_radius": 0.05}, "neck_radius: 0.05 must be < radius"),
        ("table_tennis_paddle", {"friction": -0.2}, "friction: must be a positive number"),
    ],
)
def test_every_library_parameter_is_range_checked(name, params, message):
    with pytest.raises(ValueError, match=f"object '{name}': {message}"):
        make_object(name, **params)
    with pytest.raises(ValueError, match=f"objects.mine.{message}"):  # in a config, too
        check_spec("mine", {"type": name, **params})


def test_a_missing_mesh_file_is_found_with_the_config(tmp_path):
    with pytest.raises(ValueError, match="objects.mine.mesh: no such mesh file: .*mug.stl"):
        check_spec("mine", {"mesh": str(tmp_path / "mug.stl")})
    with pytest.raises(ValueError, match="objects.mine.mesh: .*unsupported mesh format"):
        check_spec("mine", {"mesh": str(tmp_path / "mug.step")})


def test_user_mesh_becomes_an_object(tmp_path):
    mesh = trimesh.creation.annulus(r_min=0.02, r_max=0.04, height=0.03)  # not convex
    path = tmp_path / "ring.stl"
    mesh.export(path)
    obj = load_object(path, density=800.0)
    assert obj.name == "ring" and len(obj.parts) > 1
    assert all(p.is_convex for p in obj.parts)
    assert obj.mass == pytest.approx(mesh.volume * 800.0, rel=0.15)
    convex = tmp_path / "box.obj"
    trimesh.creation.box(extents=(0.05, 0.05, 0.05)).export(convex)
    assert len(load_object(convex).parts) == 1


def _open_box():
    box = trimesh.creation.box(extents=(0.05, 0.05, 0.05))
    return trimesh.Trimesh(box.vertices, box.faces[:-2])


EMPTY_PLY = "ply\nformat ascii 1.0\nelement vertex 0\nelement face 0\nend_header\n"


@pytest.mark.parametrize(
    "kind, message", [("empty", "empty"), ("open", "not watertight"), ("flat", "degenerate")]
)
def test_bad_meshes_are_refused_with_one_line(tmp_path, kind, message):
    path = tmp_path / "bad.ply"
    if kind == "empty":
        path.write_text(EMPTY_PLY)
    elif kind == "open":
        path.write_bytes(trimesh.exchange.ply.export_ply(_open_box()))
    else:
        flat = trimesh.creation.box(extents=(0.05, 0.05, 1e-6))
        path.write_bytes(trimesh.exchange.ply.export_ply(flat))
    with pytest.raises(ValueError, match=message) as error:
        load_object(path)
    assert "\n" not in str(error.value) and "bad.ply" in str(error.value)


def test_a_mesh_in_millimetres_is_refused_unless_its_unit_is_given(tmp_path):
    path = tmp_path / "big.stl"
    trimesh.creation.box(extents=(40.0, 30.0, 20.0)).export(path)
    with pytest.raises(ValueError, match="40.0 m across.*unit: mm"):
        load_object(path)
    with pytest.raises(ValueError, match="objects.crate.mesh: .*40.0 m across"):
        check_spec("crate", {"mesh": str(path)})
    obj = load_object(path, unit="mm")
    np.testing.assert_allclose(sorted(obj.extents), [0.02, 0.03, 0.04])
    assert obj.params["unit"] == "mm"
    assert load_object(path, unit="m").extents.max() == pytest.approx(40.0)


def test_a_mesh_with_nan_vertices_is_named_as_such(tmp_path):
    path = tmp_path / "nan.obj"
    box = trimesh.creation.box(extents=(0.05, 0.05, 0.05))
    vertices = box.vertices.copy()
    vertices[3, 1] = np.nan
    lines = [f"v {x} {y} {z}" for x, y, z in vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in box.faces]
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match="vertex 3 is not finite"):
        check_spec("bad", {"mesh": str(path)})


def test_a_fine_non_convex_mesh_is_refused_before_its_decomposition(tmp_path, monkeypatch):
    import graspstudy.geometry.meshes as meshes

    path = tmp_path / "ring.stl"
    trimesh.creation.annulus(r_min=0.02, r_max=0.04, height=0.02, sections=64).export(path)
    monkeypatch.setattr(meshes, "MAX_FACES", 100)
    with pytest.raises(ValueError, match=r"objects.ring.mesh: .*faces, more than the 100"):
        check_spec("ring", {"mesh": str(path)})
    decomposed = []
    monkeypatch.setattr(meshes, "convex_decomposition", lambda *a: decomposed.append(a))
    with pytest.raises(ValueError, match="decimate"):
        load_object(path)
    assert not decomposed  # refused before any work


def test_mesh_parts_are_checked_at_config_time(tmp_path):
    path = tmp_path / "box.stl"
    trimesh.creation.box(extents=(0.05, 0.05, 0.05)).export(path)
    with pytest.raises(ValueError, match="objects.crate.mesh: parts: no such mesh file"):
        check_spec("crate", {"mesh": str(path), "parts": [str(tmp_path / "missing.stl")]})


def test_unsupported_format(tmp_path):
    with pytest.raises(ValueError, match="unsupported mesh format"):
        load_object(tmp_path / "mesh.fbx")
