"""The physics engines a trial runs in, one spec each: the one place an engine is added.

An :class:`EngineSpec` names the engine's scene (a class keeping the contract of
``scene.GraspScene``), its process-wide setup, and where its own settings live: SAPIEN's are
the ``simulation`` block's top-level numbers (its timestep, solver iterations, contact
offset), another engine's a block of their own (``simulation.mujoco``) with its defaults and
its check. The trial (``graspstudy.sim.trial``) and the parameter check read the engine from
here and special-case none; the CLI's choices and the schema's enum are these names.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from . import mujoco_scene, sapien_scene
from .scene import GraspScene


@dataclass(frozen=True)
class EngineSpec:
    """One physics engine (the module's docstring). ``timestep(p)``: its step at checked
    parameters ``p``; ``settings``: the key of its own block under ``simulation`` (None:
    the top-level numbers), with its ``defaults`` and ``check`` (the block -> the block
    completed, or ``ValueError`` naming the key)."""

    name: str
    scene: type
    configure: Callable
    timestep: Callable
    settings: str | None = None
    defaults: dict = field(default_factory=dict)
    check: Callable | None = None


ENGINES: dict[str, EngineSpec] = {}


def register_engine(spec: EngineSpec, registry: dict | None = None) -> EngineSpec:
    """Add ``spec`` to ``registry`` (default :data:`ENGINES`); a name taken is refused."""
    registry = ENGINES if registry is None else registry
    if spec.name in registry:
        raise ValueError(f"an engine {spec.name!r} is registered already")
    registry[spec.name] = spec
    return spec


register_engine(
    EngineSpec(
        "sapien",  # PhysX on the CPU, the study's default
        sapien_scene.SapienScene,
        sapien_scene.configure_physx,
        lambda p: p["timestep"],
    )
)
register_engine(
    EngineSpec(
        "mujoco",  # its contact model in simulation.mujoco (docs/robot.md)
        mujoco_scene.MujocoScene,
        lambda p: mujoco_scene.configure_mujoco(),
        lambda p: p["mujoco"]["timestep"],
        settings="mujoco",
        defaults=mujoco_scene.MUJOCO_DEFAULTS,
        check=mujoco_scene.check_mujoco,
    )
)


def engine_spec(name) -> EngineSpec:
    if name not in ENGINES:
        raise ValueError(f"simulation.engine must be one of {tuple(ENGINES)}, got {name!r}")
    return ENGINES[name]


def engine_settings() -> dict:
    """Each engine's own block of settings (its key under ``simulation``) -> its spec."""
    return {spec.settings: spec for spec in ENGINES.values() if spec.settings}


def configure_engine(p) -> None:
    """The engine's process-wide settings for the trials of checked parameters ``p``."""
    engine_spec(p["engine"]).configure(p)


def open_scene(obj, pose, params) -> GraspScene:
    """A fresh scene of ``params["engine"]`` with ``obj`` and the hand at ``pose``."""
    return engine_spec(params["engine"]).scene(obj, pose, params)
