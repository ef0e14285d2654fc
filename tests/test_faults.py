"""scenes.faults: every kind of fault strikes or says why not, and none passes silently."""

from __future__ import annotations

from scenes.faults import KINDS, FaultOutcome, fault_trials_job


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
