"""Legality learned from the descriptor: presumptions, their lifting, their savings."""

from __future__ import annotations

from learner.learn import learn
from learner.legality import LearnedLegality
from learner.options import LearnOptions
from worlds.name_tags import NameTags


def test_an_action_that_changed_nothing_is_presumed_illegal_under_its_descriptor() -> None:
    legality = LearnedLegality()
    legality.observe(3, "L", changed=False)
    assert legality.presumed_illegal(3, "L")
    assert not legality.presumed_illegal(4, "L") and not legality.presumed_illegal(3, "R")


def test_seeing_the_action_legal_lifts_the_presumption_once() -> None:
    legality = LearnedLegality()
    legality.observe(3, "L", changed=False)
    legality.observe(3, "L", changed=True)
    legality.observe(3, "L", changed=False)
    assert not legality.presumed_illegal(3, "L")
    assert legality.take_newly_legal() == [(3, "L")] and legality.take_newly_legal() == []


def test_an_action_legal_first_is_never_newly_legal() -> None:
    legality = LearnedLegality()
    legality.observe(1, "G", changed=True)
    legality.observe(1, "G", changed=False)
    assert not legality.presumed_illegal(1, "G") and legality.take_newly_legal() == []


def test_deferring_presumed_illegal_candidates_saves_failed_actions_on_name_tags() -> None:
    trusting = learn(NameTags, options=LearnOptions(algo="fast", legality="trust"))
    for rule in ("defer", "defer-until-failure"):
        deferring = learn(NameTags, options=LearnOptions(algo="fast", legality=rule))
        assert deferring.failed_actions < trusting.failed_actions
        assert deferring.physical_actions < trusting.physical_actions
