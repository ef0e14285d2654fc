"""scenes.faults: every kind of fault strikes or says why not, and none passes silently."""

from __future__ import annotations

import copy

import numpy as np

from deictic.commands.faults import summary
from scenes.errors import PerceptionMismatchError
from scenes.faults import (
    HEADING_TOLERANCE,
    KINDS,
    KNOCK_REACH,
    OBJECT_TOLERANCE,
    POSE_TOLERANCE,
    STRIKE_PERIODS,
    FaultOutcome,
    Injector,
    fault_trials_job,
    faulted_action,
    fitting_instance,
    guarded_trial,
    movable_bodies,
    run_trial,
    within_reach,
)
from scenes.registry import make_env
from worlds.blocks import Blocks
from worlds.hanoi import Hanoi
from worlds.keyed_rooms import KeyedRooms
from worlds.two_rooms import TwoRooms


def test_one_trial_of_each_kind_on_two_rooms_is_never_silent() -> None:
    outcomes = fault_trials_job("two_rooms", list(range(len(KINDS))), seed=3)
    by_kind = {outcome.kind: outcome for outcome in outcomes}
    assert list(by_kind) == list(KINDS)
    assert not any(outcome.silent for outcome in outcomes)
    assert not by_kind["knock"].injected  # two_rooms has no movable object
    assert by_kind["misread_rfid"].injected and by_kind["misread_rfid"].detected
    assert "tile perceived" in by_kind["misread_rfid"].error


def test_a_change_nobody_noticed_is_silent_and_a_caught_one_is_not() -> None:
    assert FaultOutcome("push", True, False, True).silent
    assert not FaultOutcome("push", True, True, True, "after F: tile perceived ...").silent
    assert not FaultOutcome("push", False, False, True).silent


def test_a_trial_run_again_from_copies_of_its_generators_puts_every_body_where_it_was() -> None:
    """The twin a knock is judged against (scenes.faults.run_trial) is where the objects
    would be without the knock: the same trial without a fault puts every body within a
    millimetre of where it was (the stage's reset leaves the solver's warm start of the
    previous run, so not bit for bit), fifty times finer than the knock's tolerance."""
    env = make_env("blocks", np.random.default_rng(1))
    rng = np.random.default_rng(5)
    instance = Blocks.random(rng, 4)
    copies = copy.deepcopy(rng), copy.deepcopy(env.noise)
    first, _ = faulted_action(env, instance, "knock", rng, strike=False)
    positions = first.data.xpos.copy()
    env.noise = copies[1]
    second, _ = faulted_action(env, instance, "knock", copies[0], strike=False)
    assert second.target == first.target
    assert np.abs(second.data.xpos - positions).max() < OBJECT_TOLERANCE / 50
    env.close()


def test_a_base_away_from_its_twin_beyond_the_tolerance_has_changed_as_a_plain_bool() -> None:
    env = make_env("two_rooms", np.random.default_rng(0))
    env.reset(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "E"))
    injector = Injector(env, "push", np.random.default_rng(1))
    here = injector.where()
    assert injector.changed(here, here) is False
    pushed = here + np.array([POSE_TOLERANCE + 0.01, 0.0, 0.0, 0.0, 0.0, 0.0])
    turned = here + np.array([0.0, 0.0, HEADING_TOLERANCE + 1.0, 0.0, 0.0, 0.0])
    assert injector.changed(pushed, here) is True
    assert injector.changed(turned, here) is True
    env.close()


class StoppedAtReset:
    """An env whose robot stops at reset (a stage fault), before any fault is armed."""

    noise = None

    def reset(self, instance: TwoRooms) -> None:
        raise PerceptionMismatchError("after reset: RobotTile perceived (1, 0), predicted (0, 0)")


def test_a_run_stopped_before_the_fault_is_a_false_alarm_not_a_caught_fault() -> None:
    outcome = run_trial(
        StoppedAtReset(), TwoRooms.training_examples()[0], "push", np.random.default_rng(0)
    )
    assert (outcome.injected, outcome.detected, outcome.silent) == (False, True, False)
    assert outcome.error.startswith("before the fault: after reset: RobotTile perceived")
    assert summary([outcome], KINDS)["by_kind"]["push"]["false_alarms"] == 1


class BrokenAtReset:
    """An env whose stage has a bug: its reset raises a plain ValueError."""

    noise = None

    def reset(self, instance: TwoRooms) -> None:
        raise ValueError("at most 10 blocks fit the table")


def test_an_error_escaping_a_trial_is_a_stage_error_naming_world_instance_and_error() -> None:
    instance = TwoRooms.training_examples()[0]
    outcome = guarded_trial(
        BrokenAtReset(), "two_rooms", instance, "push", np.random.default_rng(0)
    )
    assert (outcome.injected, outcome.detected, outcome.silent) == (False, False, False)
    assert outcome.stage_error == (
        f"two_rooms {instance.to_json()}: ValueError: at most 10 blocks fit the table"
    )
    report = summary([outcome], KINDS)
    assert (report["stage_errors"], report["detected"], report["injected"]) == (1, 0, 0)
    assert report["by_kind"]["push"]["stage_errors"] == 1
    assert report["by_kind"]["push"]["not_struck"] == 0
    assert report["by_kind"]["push"]["false_alarms"] == 0
    assert report["stage_error_details"] == [
        {"trial": 0, "kind": "push", "error": outcome.stage_error}
    ]


def test_a_chunk_goes_on_after_a_stage_error_with_a_fresh_env(monkeypatch) -> None:
    import scenes.faults

    calls = []

    def first_breaks(env, instance, kind, rng):
        calls.append(env)
        if len(calls) == 1:
            raise RuntimeError("stage bug")
        return run_trial(env, instance, kind, rng)

    monkeypatch.setattr(scenes.faults, "run_trial", first_breaks)
    outcomes = fault_trials_job("two_rooms", [3, 4], seed=3)
    assert outcomes[0].stage_error.endswith("RuntimeError: stage bug")
    assert outcomes[1].stage_error is None and outcomes[1].injected
    assert calls[1] is not calls[0]


def test_a_trial_instance_is_the_largest_size_the_scene_holds() -> None:
    env = make_env("hanoi", np.random.default_rng(0))
    instance = fitting_instance(env, Hanoi, np.random.default_rng(0))
    env.check(instance)  # held: no BeyondSceneError
    assert instance.boxes == 4  # 5 boxes are beyond the warehouse's pallets
    env.close()


def test_a_knock_strikes_only_objects_in_reach_with_a_speed_of_half_to_two_metres_a_second():
    env = make_env("keyed_rooms", np.random.default_rng(0))
    env.reset(fitting_instance(env, KeyedRooms, np.random.default_rng(0)))
    model, data = env.stage.scene.model, env.stage.scene.data
    injector = Injector(env, "knock", np.random.default_rng(2))
    near = within_reach(model, data, injector.base)
    far = set(movable_bodies(model)) - set(near)
    assert far  # the keys of the other rooms
    base = data.xpos[injector.base][:2]
    assert all(np.linalg.norm(data.xpos[b][:2] - base) > KNOCK_REACH for b in far)
    assert injector.target is None or injector.target in near
    env.close()
    env = make_env("blocks", np.random.default_rng(0))
    env.reset(Blocks.training_examples()[0])
    injector = Injector(env, "knock", np.random.default_rng(2))
    mass = env.stage.scene.model.body_subtreemass[injector.target]
    impulse = np.linalg.norm(injector._knock_force()) * STRIKE_PERIODS * 0.01  # N s
    assert mass * 0.5 <= impulse <= mass * 2.0
    env.close()
