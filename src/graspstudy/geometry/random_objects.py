"""Objects no one here made: pybullet's 1,000 procedurally generated random objects.

pybullet ships them as package data (``pybullet_data/random_urdfs/NNN/NNN.urdf``), the objects
of simulated-grasping work (Bousmalis et al. 2018; pybullet's ``KukaDiverseObjectEnv``,
Quillen et al. 2018). Each is one link: an OBJ of overlapping convex pieces, scaled by the
URDF (0.015: blobs of about 9 x 12 x 3 cm), with the URDF's mass (0.1 kg) and lateral friction
(1.0). The study takes the pieces as the object's convex collision parts, their union as its
mesh, the URDF's friction, and a uniform density that gives the URDF's mass (the URDF's
inertia, 1 kg m^2 about every axis, is a placeholder the study does not use: the inertia
follows from the parts).

A config entry names a seeded sample of them (``{source: pybullet_random, count: N, seed:
S}``, optionally drawn only from the objects a survey's learnability table marks learnable,
``learnable_in: path``) or one of them (``{source: pybullet_random, index: I}``); the sample
expands into one object per member, ``pybullet_random_NNN``. Needs the optional extra
``pip install '.[objects]'`` (pybullet).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np

SOURCE = "pybullet_random"
PREFIX = "pybullet_random_"
INSTALL = "pip install '.[objects]' (pybullet, for its random_urdfs)"


def random_urdf_root() -> Path:
    """pybullet_data's ``random_urdfs`` folder, or a clear error naming the extra to install."""
    try:
        import pybullet_data
    except ImportError:
        raise ValueError(f"objects: source {SOURCE} needs pybullet: {INSTALL}") from None
    root = Path(pybullet_data.getDataPath()) / "random_urdfs"
    if not root.is_dir():
        raise ValueError(f"{root}: not found; pybullet_data without its random_urdfs ({INSTALL})")
    return root


def set_size() -> int:
    """How many objects the installed set holds (pybullet 3.2.7: 1000, 000 .. 999)."""
    return sum(1 for p in random_urdf_root().iterdir() if p.name.isdigit())


def urdf_properties(index: int) -> dict:
    """The mesh file, its scale, the mass (kg) and the lateral friction of object ``index``
    as its URDF states them."""
    path = random_urdf_root() / f"{index:03d}" / f"{index:03d}.urdf"
    link = ElementTree.parse(path).getroot().find("link")
    mesh = link.find("collision/geometry/mesh")
    scale = [float(s) for s in mesh.get("scale", "1 1 1").split()]
    if len(set(scale)) != 1:
        raise ValueError(f"{path}: a non-uniform mesh scale {scale} is not supported")
    return {
        "mesh": path.parent / mesh.get("filename"),
        "scale": scale[0],
        "mass": float(link.find("inertial/mass").get("value")),
        "friction": float(link.find("contact/lateral_friction").get("value")),
    }


def random_object(name: str, index: int):
    """Object ``index`` of the set as a ``GraspObject``: its OBJ's convex pieces the parts,
    their union the mesh, the URDF's friction and a density giving the URDF's mass."""
    import trimesh

    from .body import GraspObject, _union

    check_index(index, name)
    info = urdf_properties(index)
    mesh = trimesh.load(info["mesh"], force="mesh", process=True)
    mesh.apply_scale(info["scale"])
    parts = [trimesh.Trimesh(p.vertices, p.faces) for p in mesh.split(only_watertight=False)]
    bad = [i for i, part in enumerate(parts) if not part.is_convex]
    if bad:
        raise ValueError(f"{info['mesh']}: piece {bad[0]} is not convex")
    union = _union(parts, name)
    density = info["mass"] / union.volume
    params = {"source": SOURCE, "index": int(index), "mass": info["mass"]}
    return GraspObject(name, union, parts, [float(density)] * len(parts), info["friction"], params)


def check_index(index, where) -> None:
    size = set_size()
    if not isinstance(index, (int, np.integer)) or isinstance(index, bool) or not 0 <= index < size:
        raise ValueError(
            f"{where}.index: {index!r} is not an object of pybullet's random set (0 .. {size - 1})"
        )


def learnable_indices(path, where) -> list[int]:
    """The indices a survey's learnability table (``learnability.csv``) marks learnable, in
    its order."""
    import pandas as pd

    path = Path(path)
    if not path.is_file():
        raise ValueError(
            f"{where}.learnable_in: no such file: {path} (the survey's learnability.csv: "
            "snakemake --configfile workflow/configs/random_survey.yaml)"
        )
    table = pd.read_csv(path)
    missing = {"object", "learnable"} - set(table.columns)
    if missing:
        raise ValueError(f"{path}: no column {sorted(missing)[0]!r} (a learnability table?)")
    names = table[table["learnable"].astype(bool)]["object"]
    return [int(n[len(PREFIX) :]) for n in names if re.fullmatch(rf"{PREFIX}\d{{3}}", n)]


def sample(entry: dict, where: str) -> list[int]:
    """The indices of a seeded sample ``{count, seed[, learnable_in]}`` of the set."""
    count, seed = entry.get("count"), entry.get("seed", 0)
    if not isinstance(count, int) or isinstance(count, bool) or count < 1:
        raise ValueError(f"{where}.count: {count!r}; give the number of objects to draw (>= 1)")
    pool = list(range(set_size()))
    source = f"pybullet's random set holds {len(pool)}"
    if entry.get("learnable_in") is not None:
        pool = learnable_indices(entry["learnable_in"], where)
        source = f"{entry['learnable_in']} marks {len(pool)} of its objects learnable"
    if count > len(pool):
        raise ValueError(f"{where}.count: {count} objects asked for, {source}")
    rng = np.random.default_rng(seed)
    drawn = [int(i) for i in rng.choice(pool, size=count, replace=False)]
    # a member pybullet ships broken is replaced by a further draw from the rest
    while broken := [i for i in drawn if not usable(i)]:
        rest = [i for i in pool if i not in drawn]
        if len(rest) < len(broken):
            raise ValueError(
                f"{where}.count: {count} objects asked for, {source}, and "
                f"{len(broken)} of them are broken ({broken[0]:03d}: {BROKEN})"
            )
        kept = [i for i in drawn if i not in broken]
        drawn = kept + [int(i) for i in rng.choice(rest, size=len(broken), replace=False)]
        pool = [i for i in pool if i not in broken]
    return sorted(drawn)


BROKEN = "its OBJ's vertices are not finite"


def usable(index: int) -> bool:
    """Whether object ``index``'s OBJ has only finite vertices (pybullet 3.2.7 ships 168
    with every vertex NaN)."""
    path = random_urdf_root() / f"{index:03d}" / f"{index:03d}.obj"
    rows = [line.split()[1:4] for line in path.read_text().splitlines() if line.startswith("v ")]
    return bool(rows) and bool(np.isfinite(np.array(rows, dtype=float)).all())


def expand_samples(objects: dict) -> tuple[dict, dict]:
    """The config's objects with each sample entry replaced by its members
    (``pybullet_random_NNN: {source, index}``), and each sample's name -> its members."""
    expanded, members = {}, {}
    for name, spec in objects.items():
        spec = spec or {}
        source = spec.get("source")
        if source is None:
            expanded[name] = spec
            continue
        if source != SOURCE:
            raise ValueError(f"objects.{name}.source: unknown source {source!r}; known: {SOURCE}")
        keys = set(spec) - {"source", "count", "seed", "learnable_in", "index"}
        if keys:
            raise ValueError(
                f"objects.{name}.{sorted(keys)[0]}: not a key of a {SOURCE} entry "
                "(source, count, seed, learnable_in; or index)"
            )
        random_urdf_root()  # installed?
        if "index" in spec:
            check_index(spec["index"], f"objects.{name}")
            if not usable(spec["index"]):
                raise ValueError(f"objects.{name}.index: {spec['index']}: {BROKEN}")
            expanded[name] = {"source": SOURCE, "index": spec["index"]}
            continue
        names = [f"{PREFIX}{i:03d}" for i in sample(spec, f"objects.{name}")]
        for member in names:
            if member in objects or member in expanded:
                raise ValueError(f"objects.{name}: {member} is configured twice")
            expanded[member] = {"source": SOURCE, "index": int(member[len(PREFIX) :])}
        members[name] = names
    return expanded, members


def check_survey_fits(name, entry, hypotheses, per_class) -> None:
    """A sample drawn from a survey's learnable objects must be studied at no fewer
    hypotheses, and no more labeled grasps per class, than the survey judged them for."""
    import pandas as pd

    table = pd.read_csv(entry["learnable_in"])
    if not {"study_hypotheses", "per_class"} <= set(table.columns):
        return
    judged, judged_per_class = int(table["study_hypotheses"].max()), int(table["per_class"].max())
    if hypotheses < judged or per_class > judged_per_class:
        raise ValueError(
            f"objects.{name}.learnable_in: {entry['learnable_in']} judged its objects learnable "
            f"for {judged} hypotheses and {judged_per_class} labeled per class; this study has "
            f"{hypotheses} (hypotheses.count) and {per_class} (dataset.per_class)"
        )
