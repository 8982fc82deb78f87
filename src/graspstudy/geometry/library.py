"""Procedural household objects (metres, kg/m^3), each a union of convex primitives.

Dimensions follow common real objects. Hollow objects (mug, bottle, watering can, bowl, cup,
plate, pot, bucket) are thin-walled shells of their real material: each wall is a ring of
convex sectors (``_wall``), so rims and openings exist for the hand.
"""

from __future__ import annotations

import inspect

import numpy as np

from .body import GraspObject, _union

SECTIONS = 48  # facets around a cylinder: about 1 cm per facet on a 15 cm disc


def _box(extents, at=(0, 0, 0), rotation=None):
    import trimesh

    box = trimesh.creation.box(extents=extents)
    if rotation is not None:
        box.apply_transform(rotation)
    box.apply_translation(at)
    return box


def _cylinder(radius, height, at=(0, 0, 0), rotation=None, sections=SECTIONS):
    import trimesh

    cylinder = trimesh.creation.cylinder(radius=radius, height=height, sections=sections)
    if rotation is not None:
        cylinder.apply_transform(rotation)
    cylinder.apply_translation(at)
    return cylinder


def _about(axis, angle):
    from trimesh.transformations import rotation_matrix

    return rotation_matrix(angle, axis)


SHELL_SEGMENTS = 32  # sectors of a wall: 11.25 degrees apart, below the 30-degree feature angle


def _ring(radius, z, segments):
    angles = 2 * np.pi * np.arange(segments) / segments
    return np.column_stack([radius * np.cos(angles), radius * np.sin(angles), np.full(segments, z)])


def _wall(r_bottom, r_top, z_bottom, z_top, thickness, segments=SHELL_SEGMENTS):
    """A thin wall of revolution about z (a tube, or a cone's frustum) whose outer surface
    runs from radius ``r_bottom`` at ``z_bottom`` to ``r_top`` at ``z_top``, ``thickness``
    thick (normal to the wall), as ``segments`` convex ring sectors sharing their faces: the
    pieces' union is the wall exactly, with flat rims at both ends."""
    import trimesh

    slant = np.arctan2(r_top - r_bottom, z_top - z_bottom)
    inset = thickness / np.cos(slant)  # horizontal thickness of a slanted wall
    rings = [
        _ring(r_bottom, z_bottom, segments),
        _ring(r_top, z_top, segments),
        _ring(r_bottom - inset, z_bottom, segments),
        _ring(r_top - inset, z_top, segments),
    ]
    sectors = []
    for k in range(segments):
        corners = np.vstack([ring[[k, (k + 1) % segments]] for ring in rings])
        sectors.append(trimesh.convex.convex_hull(corners))
    return sectors


def _base(r_bottom, r_top, z_bottom, z_top, thickness, segments=SHELL_SEGMENTS):
    """The closed bottom of a ``_wall`` of the same outline: a solid slab ``thickness`` high
    whose sides lie on the wall's outer faces (so the union has no step there)."""
    import trimesh

    r_lid = r_bottom + (r_top - r_bottom) * thickness / (z_top - z_bottom)
    points = np.vstack(
        [_ring(r_bottom, z_bottom, segments), _ring(r_lid, z_bottom + thickness, segments)]
    )
    return trimesh.convex.convex_hull(points)


def _vessel(r_bottom, r_top, height, wall, base, segments=SHELL_SEGMENTS, z_bottom=None):
    """An open vessel centred on the origin (or standing on ``z_bottom``): a ``_wall`` and a
    ``_base``, the pieces in that order."""
    z0 = -height / 2 if z_bottom is None else z_bottom
    z1 = z0 + height
    return [
        *_wall(r_bottom, r_top, z0, z1, wall, segments),
        _base(r_bottom, r_top, z0, z1, base, segments),
    ]


# --- the library ------------------------------------------------------------------------
# Each builder returns (parts, densities, friction); dimensions in metres.


def table_tennis_paddle(
    blade_diameter=0.15,
    blade_thickness=0.01,
    handle_length=0.10,
    handle_width=0.025,
    handle_thickness=0.022,
    density=650.0,
    friction=0.8,
):
    """ITTF-style paddle: a 15 cm round blade, 1 cm thick with its rubbers, and a 10 cm
    handle along -x. Plywood and rubber, about 650 kg/m^3: about 150 g in all."""
    radius = blade_diameter / 2
    blade = _cylinder(radius, blade_thickness)
    handle = _box(
        (handle_length + 0.01, handle_width, handle_thickness),
        at=(-(radius + handle_length / 2 - 0.005), 0, 0),
    )
    return [blade, handle], [density] * 2, friction


def watering_can(
    body_radius=0.08,
    body_height=0.2,
    spout_length=0.25,
    spout_radius=0.012,
    handle_height=0.08,
    handle_thickness=0.02,
    wall_thickness=0.003,
    density=950.0,
    handle_density=300.0,
    friction=0.6,
):
    """A garden watering can (about 4 l, like a 16 cm x 20 cm moulded can): a cylindrical
    body of 3 mm HDPE (950 kg/m^3), open at the top, with the object frame at its centre; a
    spout rising at 45 degrees from the lower side (+x); a handle arch across the opening
    from the spout side to the back, its posts on the rim. Spout and handle are hollow
    mouldings, solid here at 300 kg/m^3 effective: about 0.4 kg in all."""
    half, t = body_height / 2, wall_thickness
    body = _vessel(body_radius, body_radius, body_height, t, t)
    tilt = _about((0, 1, 0), np.pi / 4)
    spout_centre = np.array(
        [
            body_radius + spout_length * np.sin(np.pi / 4) / 2 - 0.03,
            0,
            -half + 0.05 + spout_length * np.cos(np.pi / 4) / 2,
        ]
    )
    spout = _cylinder(spout_radius, spout_length, at=spout_centre, rotation=tilt, sections=24)
    post_x = body_radius - handle_thickness / 2  # flush with the wall, standing on the rim
    top_z = half + handle_height
    posts = [
        _box(
            (handle_thickness, handle_thickness, handle_height + 0.002),
            at=(x, 0, half + handle_height / 2 - 0.001),
        )
        for x in (post_x, -post_x)
    ]
    bar = _box(
        (2 * post_x + handle_thickness, handle_thickness, handle_thickness),
        at=(0, 0, top_z - handle_thickness / 2),
    )
    moulded = [spout, *posts, bar]
    return body + moulded, [density] * len(body) + [handle_density] * len(moulded), friction


def mug(
    radius=0.04,
    height=0.095,
    handle_width=0.035,
    handle_height=0.07,
    handle_thickness=0.012,
    wall_thickness=0.005,
    base_thickness=0.006,
    density=2300.0,
    friction=0.5,
):
    """A stoneware coffee mug (about 300 ml), 8 cm across and 9.5 cm tall: a 5 mm wall on a
    6 mm base, open at the top, with a C-shaped handle on +x leaving a finger hole.
    Ceramic, 2300 kg/m^3: about 0.35 kg."""
    body = _vessel(radius, radius, height, wall_thickness, base_thickness)
    outer = radius + handle_width
    t = handle_thickness
    reach = handle_width + wall_thickness / 2  # the arms end inside the wall
    arms = [
        _box((reach, t, t), at=(outer - reach / 2, 0, z))
        for z in (handle_height / 2 - t / 2, -handle_height / 2 + t / 2)
    ]
    upright = _box((t, t, handle_height), at=(outer - t / 2, 0, 0))
    parts = [*body, *arms, upright]
    return parts, [density] * len(parts), friction


def bottle(
    radius=0.035,
    body_height=0.18,
    shoulder_height=0.04,
    neck_radius=0.013,
    neck_height=0.05,
    wall_thickness=0.0035,
    neck_thickness=0.004,
    density=2500.0,
    friction=0.4,
):
    """An empty 0.7 l glass bottle, 7 cm across and 27 cm tall: cylindrical body, conical
    shoulder and a neck open at the top (1.8 cm bore), 3.5 mm soda-lime glass
    (2500 kg/m^3) with a 4 mm neck: about 0.5 kg, like a wine bottle."""
    half, t = body_height / 2, wall_thickness
    body = _vessel(radius, radius, body_height, t, 2 * t)
    shoulder = _wall(radius, neck_radius, half, half + shoulder_height, t)
    neck_bottom = half + shoulder_height - 0.002
    neck = _wall(neck_radius, neck_radius, neck_bottom, neck_bottom + neck_height, neck_thickness)
    parts = [*body, *shoulder, *neck]
    return parts, [density] * len(parts), friction


def hammer(
    handle_length=0.3,
    handle_radius=0.014,
    head_length=0.11,
    head_width=0.026,
    wood_density=700.0,
    steel_density=7850.0,
    friction=0.6,
):
    """A claw-hammer stand-in: 30 cm wooden handle along x, 11 cm steel head at its +x end
    (along y): 0.13 kg of wood and 0.6 kg of steel, so the centre of mass sits near the head."""
    handle = _cylinder(
        handle_radius, handle_length, rotation=_about((0, 1, 0), np.pi / 2), sections=24
    )
    head = _box(
        (head_width, head_length, head_width), at=(handle_length / 2 - head_width / 2, 0, 0)
    )
    # the head first: where the two overlap, the material is steel
    return [head, handle], [steel_density, wood_density], friction


def bowl(
    radius=0.08,
    height=0.06,
    wall_thickness=0.004,
    base_radius=0.045,
    segments=SHELL_SEGMENTS,
    density=2300.0,
    friction=0.5,
):
    """A 16 cm porcelain cereal bowl, 6 cm deep: a wall flaring from a 9 cm base, 4 mm
    porcelain (2300 kg/m^3), ``segments`` sectors around: about 0.28 kg."""
    parts = _vessel(base_radius, radius, height, wall_thickness, wall_thickness, segments)
    return parts, [density] * len(parts), friction


def cup(
    radius=0.04,
    base_radius=0.033,
    height=0.105,
    wall_thickness=0.003,
    base_thickness=0.01,
    density=2500.0,
    friction=0.4,
):
    """A drinking glass (a 30 cl tumbler), 8 cm across the rim, tapering to 6.6 cm at the
    base, 10.5 cm tall: a 3 mm wall on a 1 cm base of soda-lime glass (2500 kg/m^3), about
    0.24 kg."""
    parts = _vessel(base_radius, radius, height, wall_thickness, base_thickness)
    return parts, [density] * len(parts), friction


def plate(
    radius=0.135,
    well_radius=0.095,
    height=0.02,
    thickness=0.005,
    density=2300.0,
    friction=0.5,
):
    """A 27 cm dinner plate: a flat 19 cm well and a rim rising 2 cm to the edge, 5 mm
    porcelain (2300 kg/m^3), about 0.6 kg."""
    z0 = -height / 2
    rim = _wall(well_radius, radius, z0, z0 + height, thickness)
    well = _base(well_radius, radius, z0, z0 + height, thickness)
    parts = [*rim, well]
    return parts, [density] * len(parts), friction


def pot(
    radius=0.08,
    height=0.095,
    wall_thickness=0.003,
    base_thickness=0.005,
    handle_length=0.17,
    handle_width=0.025,
    handle_thickness=0.012,
    density=2700.0,
    handle_density=1400.0,
    friction=0.5,
):
    """A 16 cm saucepan (1.8 l), 9.5 cm deep: a 3 mm aluminium wall (2700 kg/m^3) on a 5 mm
    base, and a 17 cm handle along -x just below the rim (phenolic over steel, 1400 kg/m^3
    effective): about 0.7 kg."""
    body = _vessel(radius, radius, height, wall_thickness, base_thickness)
    handle = _box(
        (handle_length + wall_thickness, handle_width, handle_thickness),
        at=(-(radius + handle_length / 2 - wall_thickness / 2), 0, height / 2 - 0.015),
    )
    return [*body, handle], [density] * len(body) + [handle_density], friction


def bucket(
    radius=0.14,
    base_radius=0.115,
    height=0.26,
    wall_thickness=0.003,
    density=905.0,
    friction=0.6,
):
    """A 10 l household bucket, 28 cm across the rim, 23 cm at the base, 26 cm tall: 3 mm
    polypropylene (905 kg/m^3), no bail: about 0.7 kg."""
    parts = _vessel(base_radius, radius, height, wall_thickness, wall_thickness)
    return parts, [density] * len(parts), friction


def book(width=0.17, length=0.24, thickness=0.03, density=750.0, friction=0.5):
    """A hardback book lying flat, 24 x 17 x 3 cm, paper at 750 kg/m^3 (about 0.9 kg)."""
    return [_box((length, width, thickness))], [density], friction


def box(extents=(0.06, 0.06, 0.06), density=500.0, friction=0.5):
    """A box centred on the origin."""
    return [_box(tuple(float(e) for e in extents))], [density], friction


def cylinder(radius=0.03, height=0.1, density=500.0, friction=0.5):
    """A cylinder centred on the origin, axis along z."""
    return [_cylinder(radius, height)], [density], friction


def sphere(radius=0.03, density=500.0, friction=0.5):
    """A sphere centred on the origin."""
    import trimesh

    return [trimesh.creation.icosphere(subdivisions=3, radius=radius)], [density], friction


LIBRARY = {
    f.__name__: f
    for f in (
        table_tennis_paddle,
        watering_can,
        mug,
        bottle,
        hammer,
        bowl,
        cup,
        plate,
        pot,
        bucket,
        book,
        box,
        cylinder,
        sphere,
    )
}


def object_names() -> list[str]:
    """The names ``make_object`` knows."""
    return list(LIBRARY)


# Relations between a builder's parameters that its geometry needs, with the reason.
RELATIONS = {
    "table_tennis_paddle": [
        ("handle_width", "<", "blade_diameter", "the handle must be narrower than the blade")
    ],
    "watering_can": [
        ("spout_radius", "<", "body_radius", "the spout must be narrower than the body"),
        ("handle_thickness", "<", "body_radius", "the handle posts must stand on the body"),
        ("wall_thickness", "<", "body_radius", "the wall must be thinner than the can is wide"),
    ],
    "mug": [
        ("handle_height", "<=", "height", "the handle must fit on the body"),
        ("handle_thickness", "<", "handle_height", "the handle must have a finger hole"),
        ("wall_thickness", "<", "radius", "the wall must be thinner than the mug is wide"),
        ("base_thickness", "<", "height", "the base must be thinner than the mug is tall"),
    ],
    "bottle": [
        ("neck_radius", "<", "radius", "the neck must be narrower than the body"),
        ("wall_thickness", "<", "radius", "the wall must be thinner than the bottle is wide"),
        ("neck_thickness", "<", "neck_radius", "the neck must stay open"),
    ],
    "cup": [
        ("wall_thickness", "<", "base_radius", "the wall must be thinner than the cup is wide"),
        ("base_thickness", "<", "height", "the base must be thinner than the cup is tall"),
    ],
    "plate": [
        ("well_radius", "<", "radius", "the rim must flare outwards"),
        ("thickness", "<", "height", "the plate must be thinner than its rim is high"),
    ],
    "pot": [
        ("wall_thickness", "<", "radius", "the wall must be thinner than the pot is wide"),
        ("base_thickness", "<", "height", "the base must be thinner than the pot is tall"),
        ("handle_thickness", "<", "height", "the handle must fit below the rim"),
    ],
    "bucket": [
        ("base_radius", "<=", "radius", "the wall must not narrow upwards"),
        ("wall_thickness", "<", "base_radius", "the wall must be thinner than the base is wide"),
    ],
    "hammer": [
        ("head_width", "<", "handle_length", "the head must sit on the handle"),
        ("handle_radius", "<", "head_length", "the handle must be thinner than the head is long"),
    ],
    "bowl": [
        ("base_radius", "<", "radius", "the wall must flare outwards"),
        ("wall_thickness", "<", "height", "the wall must be thinner than the bowl is tall"),
        ("wall_thickness", "<", "base_radius", "the base must be wider than the wall is thick"),
    ],
}


def check_object_params(name: str, params: dict, prefix: str | None = None) -> None:
    """Refuse a library parameter that is unknown, of the wrong type or out of range
    (lengths, densities and frictions positive and finite, ``segments`` an integer of at
    least 3, ``extents`` three of them), naming it, before anything is built."""
    prefix = f"object {name!r}: " if prefix is None else prefix
    builder = LIBRARY[name]
    signature = inspect.signature(builder).parameters
    allowed = set(signature) | {"density", "friction"}
    for key, value in params.items():
        if key not in allowed:
            raise ValueError(
                f"{prefix}{key}: not a parameter of {name}; known: {', '.join(sorted(allowed))}"
            )
        if key == "extents":
            values = np.asarray(value, dtype=float) if _numeric(value) else None
            if (
                values is None
                or values.shape != (3,)
                or not (np.isfinite(values).all() and (values > 0).all())
            ):
                raise ValueError(
                    f"{prefix}extents: must be three positive lengths (m), got {value!r}"
                )
        elif key == "segments":
            if not (
                isinstance(value, (int, np.integer)) and not isinstance(value, bool) and value >= 3
            ):
                raise ValueError(
                    f"{prefix}segments: must be an integer of at least 3, got {value!r}"
                )
        elif not (
            isinstance(value, (int, float, np.number))
            and not isinstance(value, bool)
            and np.isfinite(value)
            and value > 0
        ):
            raise ValueError(f"{prefix}{key}: must be a positive number, got {value!r}")
    values = {k: v.default for k, v in signature.items()} | dict(params)
    for low, relation, high, reason in RELATIONS.get(name, []):
        ok = values[low] < values[high] if relation == "<" else values[low] <= values[high]
        if not ok:
            raise ValueError(
                f"{prefix}{low}: {values[low]} must be {relation} {high} ({values[high]}): {reason}"
            )


def _numeric(value) -> bool:
    try:
        np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return False
    return True


def make_object(name: str, **params) -> GraspObject:
    """Build a library object; ``params`` override its dimensions, ``density`` and ``friction``
    (each checked by ``check_object_params``)."""
    if name not in LIBRARY:
        raise ValueError(f"unknown object {name!r}; known: {', '.join(LIBRARY)}")
    check_object_params(name, params)
    builder = LIBRARY[name]
    arguments = dict(params)
    # objects of several materials (the hammer) take one density override for all parts
    uniform_density = None
    if "density" in arguments and "density" not in inspect.signature(builder).parameters:
        uniform_density = float(arguments.pop("density"))
    parts, densities, friction = builder(**arguments)
    if uniform_density is not None:
        densities = [uniform_density] * len(parts)
    mesh = _union(parts, name)
    return GraspObject(
        name, mesh, parts, [float(d) for d in densities], float(friction), dict(params)
    )
