"""recover: the way back to a safe pose after a failed step, registered as the skill `recover`."""

from __future__ import annotations

from cogplan.backends.pybullet import grasp, perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.motion import move_hand, move_joints, set_fingers
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill

RECOVER = "recover"


@skill(RECOVER)
def recover(ctx: SimContext) -> Program:
    """Let go of handles, keep a grasped item if it is really held, lift the hand and go home."""
    ctx.robot.halt()
    grasp.release_handle(ctx)
    if perception.held_item(ctx.world, ctx.robot) is None:
        grasp.release(ctx)
        yield from set_fingers(ctx, ctx.robot.params.finger_open, "opening the gripper")
    hand, orn = ctx.robot.hand_pose()
    try:
        yield from move_hand(ctx, (hand[0], hand[1], hand[2] + 0.08), orn, "lifting the hand", tolerance=0.05)
    except SkillFailed:
        pass  # blocked: going home by joints is the way out anyway
    yield from move_joints(ctx, ctx.robot.params.home, "moving the arm home")
    return True
