"""The symbolic world: atoms, states, ground actions and scenes, shared by every stage.

A leaf: it imports nothing of cogplan but the errors, and every layer may import it.
"""

from cogplan.world.actions import GroundAction
from cogplan.world.atoms import AnyOf, Atom, Goal, WorldState, goal_objects, parse_atom
from cogplan.world.domain import ActionSpec, DomainSpec, IntentSpec, load_domain
from cogplan.world.scene import Scene, SceneObject, load_scene, resolve_scene_path

__all__ = [
    "ActionSpec",
    "AnyOf",
    "Atom",
    "Goal",
    "goal_objects",
    "DomainSpec",
    "IntentSpec",
    "load_domain",
    "GroundAction",
    "Scene",
    "SceneObject",
    "WorldState",
    "load_scene",
    "parse_atom",
    "resolve_scene_path",
]
