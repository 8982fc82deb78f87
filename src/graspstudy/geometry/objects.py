"""Objects from a config entry: a library object (``library``), a user's mesh (``meshes``) or
a random object (``random_objects``), all of them ``GraspObject`` s (``body``); the public
names of those modules are importable from here."""

from __future__ import annotations

import inspect

from .body import GraspObject
from .library import LIBRARY, SHELL_SEGMENTS, check_object_params, make_object, object_names
from .meshes import MESH_SUFFIXES, check_mesh_spec, load_object
from .random_objects import check_index, random_object, random_urdf_root

__all__ = [
    "LIBRARY",
    "MESH_SUFFIXES",
    "SHELL_SEGMENTS",
    "GraspObject",
    "check_object_params",
    "check_spec",
    "load_object",
    "make_object",
    "object_from_spec",
    "object_names",
]


def object_from_spec(name: str, spec: dict) -> GraspObject:
    """An object from its config entry: ``{"mesh": path, ...}`` for a user mesh, otherwise a
    library object (``type``, default the entry's name) with parameter overrides."""
    spec = dict(spec or {})
    if "source" in spec:
        return random_object(name, spec["index"])
    if "mesh" in spec:
        path = spec.pop("mesh")
        return load_object(path, name=name, **spec)
    kind = spec.pop("type", name)
    obj = make_object(kind, **spec)
    obj.name = name
    return obj


def check_spec(name: str, spec: dict) -> None:
    """Refuse an unknown object type, an unknown or out-of-range parameter, or a mesh file
    that is not there, before any work, naming it."""
    spec = dict(spec or {})
    if "source" in spec:
        if set(spec) != {"source", "index"}:  # a sample is expanded first (study.config)
            raise ValueError(f"objects.{name}: a {spec['source']} entry names an index")
        check_index(spec["index"], f"objects.{name}")
        random_urdf_root()
        return
    if "mesh" in spec:
        check_mesh_spec(name, spec)
        spec.pop("mesh")
        allowed = set(inspect.signature(load_object).parameters) - {"path", "name"}
        for key in spec:
            if key not in allowed:
                raise ValueError(
                    f"objects.{name}.{key}: not a parameter of mesh; known: "
                    f"{', '.join(sorted(allowed))}"
                )
        return
    kind = spec.pop("type", name)
    if kind not in LIBRARY:
        raise ValueError(
            f"objects.{name}: unknown object type {kind!r}; known: "
            f"{', '.join(LIBRARY)} (or give a mesh: path)"
        )
    check_object_params(kind, spec, f"objects.{name}.")
