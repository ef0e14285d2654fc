"""Typed refusals: the reason names what was sensed, and nothing took time."""

import enum

from skills.result import SkillStatus, refused_as, refused_for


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
