"""Each skill judged on the physics it claims, read straight from PyBullet."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest

from cogplan.backends.base import SkillStatus
from cogplan.world import Atom
from checks import body_of, finger_contacts, in_sight, joint, position, resting_on

pytestmark = pytest.mark.pybullet


def test_initial_perception_matches_the_scene(backend, kitchen):
    state = backend.perceive_state()
    for atom in kitchen.initial_state:
        if atom.predicate == "clean" and atom.args[0] in backend.world.items:
            continue  # an item's dirt is simulated with the appliances that rinse it
        assert atom in state, atom
    assert Atom("clean", ("counter",)) not in state
    assert Atom("clean", ("table",)) not in state


def test_pick_lifts_the_cup_in_both_fingers(backend, succeed):
    start = position(backend, "red_cup")
    succeed(backend, "pick", "red_cup", "counter")
    assert position(backend, "red_cup")[2] > start[2] + 0.05
    assert all(n > 0 for n in finger_contacts(backend, "red_cup"))
    state = backend.perceive_state()
    assert Atom("holding", ("red_cup",)) in state
    assert Atom("on", ("red_cup", "counter")) not in state
    assert Atom("hand-empty") not in state


def test_place_leaves_the_cup_resting_on_the_table(backend, succeed):
    succeed(backend, "pick", "red_cup", "counter")
    succeed(backend, "place", "red_cup", "table")
    assert resting_on(backend, "red_cup", "table")
    assert finger_contacts(backend, "red_cup") == [0, 0]
    state = backend.perceive_state()
    assert Atom("on", ("red_cup", "table")) in state
    assert Atom("hand-empty") in state


def test_pick_goes_where_the_cup_really_is(backend, succeed):
    moved = (3.85, 3.72, 0.9 + 0.05 + 0.002)  # further along and deeper on the counter
    backend.set_object_position("red_cup", moved)
    succeed(backend, "pick", "red_cup", "counter")
    held = position(backend, "red_cup")
    assert np.hypot(held[0] - moved[0], held[1] - moved[1]) < 0.45  # carried from there, over the base
    assert all(n > 0 for n in finger_contacts(backend, "red_cup"))
    assert Atom("holding", ("red_cup",)) in backend.perceive_state()


def test_pick_fails_when_the_cup_is_gone(backend, run_skill):
    backend.set_object_position("red_cup", (0.42, 3.2, 1.652))  # on top of the fridge, out of reach
    skill = run_skill(backend, "pick", "red_cup", "counter")
    assert skill.step() is SkillStatus.FAILED
    assert Atom("hand-empty") in backend.perceive_state()


def test_drawer_slides_open_and_shut(backend, succeed):
    succeed(backend, "open", "drawer")
    assert joint(backend, "drawer") > 0.3
    assert Atom("open", ("drawer",)) in backend.perceive_state()
    succeed(backend, "close", "drawer")
    assert joint(backend, "drawer") < 0.03
    assert Atom("open", ("drawer",)) not in backend.perceive_state()


def test_fridge_door_swings_open_and_shut(backend, succeed):
    succeed(backend, "open", "fridge")
    assert joint(backend, "fridge") > 1.3  # radians
    assert Atom("open", ("fridge",)) in backend.perceive_state()
    succeed(backend, "close", "fridge")
    assert joint(backend, "fridge") < 0.03
    assert Atom("open", ("fridge",)) not in backend.perceive_state()


def test_take_out_needs_the_fridge_open(backend, run_skill):
    skill = run_skill(backend, "take-out", "apple", "fridge")
    assert skill.step() is SkillStatus.FAILED
    assert "closed" in skill.feedback


def test_apple_out_of_the_fridge(backend, succeed):
    shelf = position(backend, "apple")[2]
    succeed(backend, "open", "fridge")
    succeed(backend, "take-out", "apple", "fridge")
    assert position(backend, "apple")[2] > shelf + 0.05
    assert all(n > 0 for n in finger_contacts(backend, "apple"))
    state = backend.perceive_state()
    assert Atom("holding", ("apple",)) in state
    assert Atom("in", ("apple", "fridge")) not in state


def test_spoon_from_the_drawer_into_the_sink(backend, succeed):
    succeed(backend, "open", "drawer")
    succeed(backend, "take-out", "spoon", "drawer")
    assert Atom("holding", ("spoon",)) in backend.perceive_state()
    succeed(backend, "put-in", "spoon", "sink")
    lo, hi = p.getAABB(body_of(backend, "spoon"), physicsClientId=backend.client)
    sink = backend.world.furniture["sink"]
    x0, y0 = sink.center
    assert abs((lo[0] + hi[0]) / 2 - x0) < sink.depth / 2 and abs((lo[1] + hi[1]) / 2 - y0) < sink.depth / 2
    assert sink.shape.top - sink.shape.interior.hi[2] + 0.05 < lo[2] < sink.shape.top  # below the basin's rim
    state = backend.perceive_state()
    assert Atom("in", ("spoon", "sink")) in state
    assert Atom("hand-empty") in state


def test_cup_put_in_the_drawer_rides_in_it_when_shut(backend, succeed):
    c = backend.client
    drawer = backend.world.furniture["drawer"]
    succeed(backend, "open", "drawer")
    succeed(backend, "pick", "red_cup", "counter")
    succeed(backend, "put-in", "red_cup", "drawer")
    cup = body_of(backend, "red_cup")
    lo, hi = p.getAABB(cup, physicsClientId=c)
    box_lo, box_hi = p.getAABB(drawer.body, 0, physicsClientId=c)
    assert all(box_lo[i] <= lo[i] and hi[i] <= box_hi[i] for i in (0, 1)), (lo, hi, box_lo, box_hi)
    assert p.getContactPoints(cup, drawer.body, -1, 0, physicsClientId=c)  # standing on the drawer's bottom
    assert Atom("in", ("red_cup", "drawer")) in backend.perceive_state()
    before = position(backend, "red_cup")
    succeed(backend, "close", "drawer")
    after = position(backend, "red_cup")
    nx, ny = drawer.normal
    assert (before[0] - after[0]) * nx + (before[1] - after[1]) * ny > 0.25  # slid in with the drawer
    state = backend.perceive_state()
    assert Atom("in", ("red_cup", "drawer")) in state
    assert Atom("open", ("drawer",)) not in state


def test_sponge_wipes_the_counter_clean(backend, succeed):
    marks = list(backend.world.marks["counter"])
    assert marks
    succeed(backend, "take-out", "sponge", "sink")
    succeed(backend, "clean", "counter", "sponge")
    c = backend.client
    existing = {p.getBodyUniqueId(i, physicsClientId=c) for i in range(p.getNumBodies(physicsClientId=c))}
    assert not existing & set(marks)
    state = backend.perceive_state()
    assert Atom("clean", ("counter",)) in state
    assert Atom("clean", ("table",)) not in state
    assert Atom("holding", ("sponge",)) in state


def test_find_sees_the_blue_book(backend, succeed):
    succeed(backend, "navigate", "kitchen", "living_room")
    succeed(backend, "find", "blue_book", "bookshelf")
    assert in_sight(backend, "blue_book")
    assert Atom("found", ("blue_book",)) in backend.perceive_state()
    succeed(backend, "navigate", "living_room", "kitchen")
    assert Atom("found", ("blue_book",)) in backend.perceive_state()  # found stays found


def test_find_fails_when_the_book_was_moved_away(backend, succeed, run_skill):
    backend.set_object_position("blue_book", (0.5, 0.4, 0.076))  # kitchen floor, far out of view
    succeed(backend, "navigate", "kitchen", "living_room")
    skill = run_skill(backend, "find", "blue_book", "bookshelf")
    assert skill.step() is SkillStatus.FAILED
    assert not in_sight(backend, "blue_book")
    assert Atom("found", ("blue_book",)) not in backend.perceive_state()


def test_red_book_handed_to_the_user(backend, succeed):
    succeed(backend, "navigate", "kitchen", "coffee_table")
    succeed(backend, "pick", "red_book", "coffee_table")
    succeed(backend, "navigate", "coffee_table", "user")
    succeed(backend, "hand-over", "red_book")
    assert finger_contacts(backend, "red_book") == [0, 0]  # the gripper is free
    user = backend.world.waypoints["user"]
    book = position(backend, "red_book")
    assert np.hypot(book[0] - user[0], book[1] - user[1]) < 0.95 and book[2] > 0.5  # in the operator's hand
    pose = backend.robot.base_pose()
    assert np.hypot(pose.x - user[0], pose.y - user[1]) < 0.8
    backend.advance(240)
    assert np.allclose(position(backend, "red_book"), book, atol=0.01)  # held there, not falling
    state = backend.perceive_state()
    assert Atom("delivered", ("red_book",)) in state
    assert Atom("hand-empty") in state
    assert Atom("robot-at", ("user",)) in state
    assert Atom("robot-at", ("living_room",)) not in state


def test_navigate_goes_through_the_doorway(backend, succeed, kitchen):
    succeed(backend, "navigate", "kitchen", "living_room")
    pose = backend.robot.base_pose()
    assert 5.0 < pose.x < 10.0
    assert Atom("robot-at", ("living_room",)) in backend.perceive_state()
    path = backend.ctx.last_path
    lo, hi = kitchen.layout["walls"]["doorway"]
    for (x0, y0), (x1, y1) in zip(path, path[1:]):
        if (x0 - 5.0) * (x1 - 5.0) < 0:
            y = y0 + (y1 - y0) * (5.0 - x0) / (x1 - x0)
            assert lo + 0.2 < y < hi - 0.2


def test_recover_after_an_interrupted_grasp_brings_the_arm_home(backend):
    from cogplan.world import GroundAction

    top = p.getAABB(body_of(backend, "red_cup"), physicsClientId=backend.client)[1][2]
    skill = backend.start(GroundAction("pick", ("red_cup", "counter")))
    for _ in range(400):  # until the hand is down round the cup
        assert skill.step() is SkillStatus.RUNNING, skill.feedback
        if backend.robot.hand_pose()[0][2] < top:
            break
    skill.cancel()
    assert not np.allclose(backend.robot.arm_joints(), backend.robot.params.home, atol=0.05)
    recovery = backend.recover(GroundAction("pick", ("red_cup", "counter")))
    for _ in range(500):
        if recovery.step() is not SkillStatus.RUNNING:
            break
    assert recovery.step() is SkillStatus.SUCCEEDED
    assert np.allclose(backend.robot.arm_joints(), backend.robot.params.home, atol=0.05)
    assert finger_contacts(backend, "red_cup") == [0, 0]
    assert Atom("hand-empty") in backend.perceive_state()


def test_recover_keeps_a_grasped_item(backend, succeed):
    succeed(backend, "pick", "red_cup", "counter")
    from cogplan.world import GroundAction

    recovery = backend.recover(GroundAction("place", ("red_cup", "table")))
    for _ in range(500):
        if recovery.step() is not SkillStatus.RUNNING:
            break
    assert recovery.step() is SkillStatus.SUCCEEDED
    assert Atom("holding", ("red_cup",)) in backend.perceive_state()


def test_unknown_action_fails_without_raising(backend, run_skill):
    from cogplan.world import GroundAction

    skill = backend.start(GroundAction("juggle", ("ball",)))
    assert skill.step() is SkillStatus.FAILED
    assert "juggle" in skill.feedback


def test_cancel_stops_the_base_where_it_is(backend):
    from cogplan.world import GroundAction

    skill = backend.start(GroundAction("navigate", ("kitchen", "living_room")))
    for _ in range(25):  # well under way
        assert skill.step() is SkillStatus.RUNNING
    skill.cancel()
    assert skill.step() is SkillStatus.FAILED
    c = backend.client
    before = np.array(p.getBasePositionAndOrientation(backend.robot.body, physicsClientId=c)[0])
    track = []
    for _ in range(10):  # a second of whatever runs next
        backend.advance(backend.sim.steps_per_tick)
        track.append(np.array(p.getBasePositionAndOrientation(backend.robot.body, physicsClientId=c)[0]))
    assert np.linalg.norm(track[-1] - before) < 0.03  # at most the lag of the base behind its held pose
    assert np.linalg.norm(track[-1] - track[2]) < 2e-3  # and then it stands still


def test_pick_fails_when_the_cup_is_on_another_surface(backend, run_skill):
    # The skill acts on the surface its action names: the executor replans to fetch it from the table.
    backend.set_object_position("red_cup", (1.3, 1.15, 0.75 + 0.05 + 0.002))  # moved to the table by hand
    skill = run_skill(backend, "pick", "red_cup", "counter")
    assert skill.step() is SkillStatus.FAILED
    assert "not on the counter" in skill.feedback and "table" in skill.feedback
    assert Atom("hand-empty") in backend.perceive_state()


def test_find_inside_sees_the_spoon_only_once_the_drawer_is_open(backend, succeed, run_skill):
    shut = run_skill(backend, "find-inside", "spoon", "drawer")
    assert shut.step() is SkillStatus.FAILED
    assert Atom("found", ("spoon",)) not in backend.perceive_state()
    succeed(backend, "open", "drawer")
    succeed(backend, "find-inside", "spoon", "drawer")
    assert in_sight(backend, "spoon")
    assert Atom("found", ("spoon",)) in backend.perceive_state()
