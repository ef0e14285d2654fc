"""Typed refusals: the reason names what was sensed, and nothing took time."""

import enum

from skills.result import SkillResult, SkillStatus, combined, refused_as, refused_for


class _Why(enum.Enum):
    FULL = "the hand already holds something"


def test_a_refusal_for_a_kind_names_the_kind_and_its_phrase_and_took_no_time():
    result = refused_for(_Why.FULL)
    assert result.status is SkillStatus.REFUSED and not result.done
    assert result.reason == "FULL: the hand already holds something"
    assert (result.sim_seconds, result.steps) == (0.0, 0)


def test_a_refusal_with_a_detail_gives_the_phrase_then_what_was_sensed():
    result = refused_as(_Why.FULL, "the left hand reads tag T3")
    assert result.status is SkillStatus.REFUSED
    assert result.reason == "the hand already holds something: the left hand reads tag T3"
    assert (result.sim_seconds, result.steps) == (0.0, 0)


def test_a_sequence_of_done_skills_is_done_with_their_time_and_steps_summed():
    parts = [
        SkillResult(SkillStatus.DONE, "", 1.5, 750),
        SkillResult(SkillStatus.DONE, "", 0.5, 250),
    ]
    assert combined(parts) == SkillResult(SkillStatus.DONE, "", 2.0, 1000)


def test_a_sequence_fails_with_its_first_failed_part_or_a_check_afterwards():
    parts = [
        SkillResult(SkillStatus.DONE, "", 1.0, 500),
        SkillResult(SkillStatus.FAILED, "NOTHING_GRASPED", 2.0, 1000),
    ]
    assert combined(parts).reason == "NOTHING_GRASPED"
    checked = combined(parts[:1], "the hand reads no tag")
    assert (checked.status, checked.reason, checked.steps) == (
        SkillStatus.FAILED,
        "the hand reads no tag",
        500,
    )
