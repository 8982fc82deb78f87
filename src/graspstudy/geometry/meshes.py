"""A user's mesh (OBJ, STL, PLY or GLB, in metres or a stated unit) as a graspable body:
read, checked (watertight, a plausible size, within CoACD's reach) and split into convex
parts."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .body import GraspObject, _single_mesh

# trimesh (about a second to import) is imported where a mesh is built or read: the
# Snakefile checks every config with this package (check_spec) before each run and job
if TYPE_CHECKING:
    import trimesh

MESH_SUFFIXES = (".obj", ".stl", ".ply", ".glb")
LARGE_MESH = 2.0  # metres across: beyond this a mesh is probably in millimetres


def _mesh_file_problem(path) -> str | None:
    """What keeps ``path`` from being read as a mesh (its format, or no such file), if any."""
    path = Path(path)
    if path.suffix.lower() not in MESH_SUFFIXES:
        return f"{path}: unsupported mesh format; use one of {', '.join(MESH_SUFFIXES)}"
    if not path.is_file():
        return f"no such mesh file: {path}"
    return None


def load_object(
    path, name=None, density=1000.0, friction=0.5, parts=None, seed=0, unit=None
) -> GraspObject:
    """A user mesh (OBJ, STL, PLY or GLB) as an object, in metres: ``unit`` ``"mm"`` or
    ``"cm"`` scales it (and its parts) to metres; a mesh more than ``LARGE_MESH`` across is
    refused unless ``unit`` says so, as millimetres read as metres.

    Its convex pieces are ``parts`` (mesh files) if given, the mesh itself if it is convex,
    else a CoACD convex decomposition (deterministic for ``seed``; at most ``MAX_FACES``
    faces: decimate a finer mesh first, or give its parts).
    """
    path = Path(path)
    mesh = _read_mesh(path, unit)
    _check_mesh(mesh, path, unit)
    if parts:
        pieces = [_read_mesh(Path(p), unit) for p in parts]
        bad = [p for p, piece in zip(parts, pieces) if not piece.is_convex]
        if bad:
            raise ValueError(f"{bad[0]}: a part must be convex")
    elif mesh.is_convex:
        pieces = [mesh.copy()]
    else:
        _check_decomposable(mesh, path)
        pieces = convex_decomposition(mesh, seed)
    if not float(density) > 0 or not float(friction) > 0:
        raise ValueError(f"{path}: density and friction must be positive")
    params = {"mesh": str(path), "density": density, "friction": friction}
    if unit is not None:
        params["unit"] = unit
    return GraspObject(
        name or path.stem, mesh, pieces, [float(density)] * len(pieces), float(friction), params
    )


UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
# CoACD's time and memory grow with the faces: beyond this a mesh is decimated first
MAX_FACES = 50_000


def _read_mesh(path: Path, unit=None) -> trimesh.Trimesh:
    import trimesh

    problem = _mesh_file_problem(path)
    if problem:
        raise ValueError(problem)
    if unit is not None and unit not in UNITS:
        raise ValueError(f"{path}: unit must be one of {', '.join(UNITS)}, got {unit!r}")
    # as stored: trimesh's processing drops non-finite vertices, leaving holes
    vertices = trimesh.load(path, force="mesh", process=False).vertices
    if not np.isfinite(vertices).all():
        row = int(np.flatnonzero(~np.isfinite(vertices).all(axis=1))[0])
        raise ValueError(f"{path}: vertex {row} is not finite (NaN or infinite coordinates)")
    mesh = _single_mesh(trimesh.load(path, force="mesh"))
    if unit not in (None, "m"):
        mesh.apply_scale(UNITS[unit])
    return mesh


def _check_decomposable(mesh, path) -> None:
    if len(mesh.faces) > MAX_FACES:
        raise ValueError(
            f"{path}: {len(mesh.faces):,} faces, more than the {MAX_FACES:,} a convex "
            "decomposition is run on; decimate the mesh first (e.g. trimesh's "
            "simplify_quadric_decimation) or give its convex parts (parts:)"
        )


def check_mesh_spec(name: str, spec: dict) -> None:
    """What ``graspstudy object`` would refuse of a mesh entry, found at config time: the
    files (mesh and parts), finite vertices, a closed mesh, its size in its unit, and the
    face count of a mesh to decompose."""
    unit = spec.get("unit")
    try:
        mesh = _read_mesh(Path(spec["mesh"]), unit)
        _check_mesh(mesh, spec["mesh"], unit)
        parts = spec.get("parts") or []
        for part in parts:
            problem = _mesh_file_problem(part)
            if problem:
                raise ValueError(f"parts: {problem}")
        if not parts and not mesh.is_convex:
            _check_decomposable(mesh, spec["mesh"])
    except ValueError as error:
        raise ValueError(f"objects.{name}.mesh: {error}") from None


def _check_mesh(mesh, path, unit=None) -> None:
    if len(mesh.faces) == 0:
        raise ValueError(f"{path}: the mesh is empty (no faces)")
    if not mesh.is_watertight:
        raise ValueError(f"{path}: the mesh is not watertight (it has holes or open edges)")
    if not mesh.volume > 1e-9 or mesh.extents.min() < 1e-4:
        raise ValueError(
            f"{path}: the mesh is degenerate (volume {mesh.volume:.3g} m^3, "
            f"extents {np.round(mesh.extents, 5).tolist()} m)"
        )
    if mesh.extents.max() > LARGE_MESH and unit is None:
        raise ValueError(
            f"{path}: the mesh is {mesh.extents.max():.1f} m across; meshes are read in "
            "metres: if it is in millimetres say unit: mm (or unit: m if it is that large)"
        )


def convex_decomposition(mesh, seed=0) -> list[trimesh.Trimesh]:
    """CoACD's approximate convex decomposition (collision-aware, deterministic for a seed)."""
    import coacd
    import trimesh

    coacd.set_log_level("error")
    result = coacd.run_coacd(coacd.Mesh(mesh.vertices, mesh.faces), threshold=0.05, seed=seed)
    return [trimesh.Trimesh(vertices, faces) for vertices, faces in result]
