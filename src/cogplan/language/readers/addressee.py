"""Commands addressed to one robot of several: "Robot 2, bring me the apple" is the apple brought by robot 2 alone.

The address is split off the command, and the other robots are kept out of its plan as things a
constraint keeps untouched are: with nowhere to stand and no hand, they cannot act. The robots are
the scene's objects of type robot (world.robots), named as people say them: "robot 2", "robot two",
"the second robot", at the start of the command or at its end after a comma.
"""

from __future__ import annotations

import re

from cogplan.errors import UnknownObject
from cogplan.language.readers.constraints import Constraints
from cogplan.world import Scene
from cogplan.world.robots import NUMBERS, ORDINALS

_WHO = (rf"(?:the\s+)?(?:{'|'.join(ORDINALS)})\s+robot"
        rf"|robot\s*(?:number\s*)?(?:\d+|{'|'.join(NUMBERS)})\b")
_AT_START = re.compile(rf"^\s*(?:hey\s+|ok\s+|okay\s+)?(?P<who>{_WHO})\s*[,:;]\s*", re.IGNORECASE)
_AT_END = re.compile(rf"\s*,\s*(?P<who>{_WHO})\s*[.!]?\s*$", re.IGNORECASE)


def split_addressee(text: str, scene: Scene) -> tuple[str, Constraints | None]:
    """`text` without its address, and the constraint keeping the other robots out; None when it names no robot."""
    for pattern in (_AT_START, _AT_END):
        match = pattern.search(text)
        if match is None:
            continue
        said = re.sub(r"\s+", " ", match.group("who").lower()).removeprefix("the ")
        robot = _robot_called(said, scene)
        if robot is None:
            continue
        others = tuple(name for name in scene.robots if name != robot)
        return (text[:match.start()] + text[match.end():]).strip(), Constraints(untouched=others,
                                                                                said=(f"{said} does it",))
    return text, None


def _robot_called(said: str, scene: Scene) -> str | None:
    if not re.search(r"\brobot\b", said):
        return None
    robots = [obj for obj in scene.objects.values() if obj.type == "robot"]
    for obj in robots:
        if said in obj.names:
            return obj.name
    known = ", ".join(obj.names[0] for obj in robots) or "one robot, which takes no name (--robots N adds more)"
    raise UnknownObject(f"there is no {said} here; the robots are: {known}", [obj.names[0] for obj in robots])
