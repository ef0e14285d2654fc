"""deictic faults: counts by kind, and one-line errors for bad arguments."""

from __future__ import annotations

import pytest

from deictic.cli import main
from deictic.commands.faults import summary
from scenes.faults import KINDS, FaultOutcome
from tests.conftest import staged_but_inspect


def test_the_summary_counts_detected_silent_harmless_and_unstruck_faults_by_kind() -> None:
    outcomes = [
        FaultOutcome("push", True, True, True, "after F: tile perceived"),
        FaultOutcome("push", True, False, False),
        FaultOutcome("knock", False, False, False),
        FaultOutcome("stuck_wheel", True, False, True),
        FaultOutcome("blind_camera", False, True, False, "spurious"),
        FaultOutcome("misread_rfid", False, False, False, stage_error="two_rooms {}: KeyError: 3"),
    ]
    report = summary(outcomes, KINDS)
    assert (report["injected"], report["detected"], report["silent"], report["harmless"]) == (
        3,
        1,
        1,
        1,
    )
    assert report["by_kind"]["knock"]["not_struck"] == 1
    assert report["by_kind"]["blind_camera"]["false_alarms"] == 1
    assert report["first_silent"] == ["stuck_wheel"]
    assert report["silent_trials"] == [3]
    assert report["false_alarm_details"] == [
        {"trial": 4, "kind": "blind_camera", "error": "spurious"}
    ]
    assert report["stage_errors"] == 1
    assert report["by_kind"]["misread_rfid"]["not_struck"] == 0


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["two_rooms", "--backend", "symbolic"], "--backend 'symbolic' has no faults to inject"),
        (["two_rooms", "--trials", "0"], "--trials 0 must be a positive number"),
        (
            ["inspect"],
            f"world 'inspect' has no MuJoCo scene; valid: {staged_but_inspect()}",
        ),
    ],
)
@pytest.mark.usefixtures("inspect_unstaged")
def test_bad_arguments_are_one_line_errors(argv, message, capsys) -> None:
    assert main(["faults", *argv]) == 2
    assert capsys.readouterr().err.startswith(f"deictic: error: {message}")
