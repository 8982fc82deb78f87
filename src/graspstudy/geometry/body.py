"""A graspable rigid body: its convex ``parts`` (what the physics simulates) and ``mesh``,
their watertight boolean union (what vision sees and what recordings show), with its
densities and friction; saved and loaded as a folder. The object type every builder, mesh
reader and random source returns (``library``, ``meshes``, ``random_objects``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..base.io import atomic_output, read_json, write_json

# trimesh (about a second to import) is imported where a mesh is built or read: the
# Snakefile checks every config with this package (check_spec) before each run and job
if TYPE_CHECKING:
    import trimesh


@dataclass
class GraspObject:
    name: str
    mesh: trimesh.Trimesh
    parts: list[trimesh.Trimesh]
    densities: list[float]  # kg/m^3, one per part
    friction: float
    params: dict = field(default_factory=dict)

    @property
    def mass(self) -> float:
        return self.mass_properties()[0]

    def mass_properties(self):
        """(mass, centre of mass, inertia about it), counting overlapping parts once: each
        part contributes only what earlier parts do not already cover."""
        import trimesh

        if not hasattr(self, "_mass_properties"):
            mass, first_moment, inertia = 0.0, np.zeros(3), np.zeros((3, 3))
            covered = None
            for part, density in zip(self.parts, self.densities):
                piece = (
                    part
                    if covered is None
                    else trimesh.boolean.difference([part, covered], engine="manifold")
                )
                covered = (
                    part
                    if covered is None
                    else trimesh.boolean.union([covered, part], engine="manifold")
                )
                if piece.volume <= 0:
                    continue
                piece.density = density
                mass += piece.mass
                first_moment += piece.mass * piece.center_mass
                inertia += piece.moment_inertia_frame(np.eye(4))  # about the object origin
            com = first_moment / mass
            inertia -= mass * (com @ com * np.eye(3) - np.outer(com, com))
            self._mass_properties = (float(mass), com, inertia)
        return self._mass_properties

    def principal_inertia(self):
        """(mass, centre of mass, principal axes as a wxyz quaternion, principal moments):
        what a physics engine takes."""
        if not hasattr(self, "_principal_inertia"):
            from scipy.spatial.transform import Rotation

            mass, com, inertia = self.mass_properties()
            moments, axes = np.linalg.eigh(inertia)
            if np.linalg.det(axes) < 0:
                axes[:, 0] *= -1
            quaternion = Rotation.from_matrix(axes).as_quat(scalar_first=True)
            self._principal_inertia = (mass, com, quaternion, np.maximum(moments, 1e-9))
        return self._principal_inertia

    def size_about_centre(self) -> float:
        """The largest distance of the mesh from the centre of mass (m): the length that
        scales torques to forces in the Ferrari-Canny epsilon."""
        if not hasattr(self, "_size_about_centre"):
            centre = self.mass_properties()[1]
            self._size_about_centre = float(
                np.linalg.norm(self.mesh.vertices - centre, axis=1).max()
            )
        return self._size_about_centre

    @property
    def extents(self) -> np.ndarray:
        return self.mesh.extents

    def summary(self) -> dict:
        return {
            "name": self.name,
            "mass": self.mass,
            "friction": self.friction,
            "extents": self.extents.tolist(),
            "densities": self.densities,
            "parts": [f"parts/part_{i:03d}.obj" for i in range(len(self.parts))],
            "params": self.params,
        }

    def save(self, directory) -> None:
        """``object.glb`` (visual mesh), ``parts/part_NNN.obj`` (convex collision parts) and,
        last, ``object.json``; each file is written atomically."""
        directory = Path(directory)
        for stale in (directory / "parts").glob("part_*.obj"):
            stale.unlink()
        with atomic_output(directory / "object.glb") as tmp:
            self.mesh.export(tmp, file_type="glb")
        for i, part in enumerate(self.parts):
            with atomic_output(directory / "parts" / f"part_{i:03d}.obj") as tmp:
                part.export(tmp, file_type="obj", include_normals=False)
        write_json(self.summary(), directory / "object.json")

    @classmethod
    def load(cls, directory) -> GraspObject:
        """Read an object written by :meth:`save`: its folder, or the ``object.json`` in
        it. A missing or corrupt file raises ``ValueError`` naming it."""
        import trimesh

        directory = Path(directory)
        if directory.name == "object.json":
            directory = directory.parent
        keys = ("name", "parts", "densities", "friction", "params")
        info = read_json(directory / "object.json", keys)
        files = [directory / "object.glb", *(directory / p for p in info["parts"])]
        missing = [f for f in files if not f.is_file()]
        if missing:
            raise ValueError(f"{missing[0]}: no such file (listed by {directory}/object.json)")
        mesh = _single_mesh(trimesh.load(files[0], force="mesh"))
        parts = [_single_mesh(trimesh.load(f, force="mesh")) for f in files[1:]]
        return cls(info["name"], mesh, parts, info["densities"], info["friction"], info["params"])


def _single_mesh(mesh) -> trimesh.Trimesh:
    """A plain Trimesh; duplicate vertices (as STL stores them) are merged only when the mesh
    is not closed as it is, since merging can collapse the fine features of a union."""
    import trimesh

    plain = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    if plain.is_watertight:
        return plain
    return trimesh.Trimesh(mesh.vertices, mesh.faces, process=True)


def _union(parts, name) -> trimesh.Trimesh:
    import trimesh

    mesh = parts[0].copy() if len(parts) == 1 else trimesh.boolean.union(parts, engine="manifold")
    mesh = _single_mesh(mesh)
    if not mesh.is_watertight:
        raise ValueError(f"object {name!r}: the union of its parts is not watertight")
    return mesh
