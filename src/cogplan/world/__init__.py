"""The symbolic world: atoms, states, ground actions and scenes, shared by every stage."""

from cogplan.world.actions import GroundAction
from cogplan.world.atoms import Atom, WorldState, parse_atom
from cogplan.world.scene import Scene, SceneObject, load_scene, resolve_scene_path

__all__ = [
    "Atom",
    "GroundAction",
    "Scene",
    "SceneObject",
    "WorldState",
    "load_scene",
    "parse_atom",
    "resolve_scene_path",
]
