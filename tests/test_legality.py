"""Legality learned from the descriptor: presumptions, their lifting, their savings."""

from __future__ import annotations

from learner.learn import learn
from learner.legality import LearnedLegality
from learner.options import LearnOptions
from worlds.hanoi import Hanoi
from worlds.name_tags import NameTags


def test_an_action_that_changed_nothing_is_presumed_illegal_under_its_descriptor() -> None:
    legality = LearnedLegality()
    legality.observe(3, "L", changed=False)
    assert legality.presumed_illegal(3, "L")
    assert not legality.presumed_illegal(4, "L") and not legality.presumed_illegal(3, "R")


def test_seeing_the_action_legal_lifts_the_presumption_for_good() -> None:
    legality = LearnedLegality()
    legality.observe(3, "L", changed=False)
    legality.observe(3, "L", changed=True)
    legality.observe(3, "L", changed=False)
    assert not legality.presumed_illegal(3, "L")


def test_deferring_presumed_illegal_candidates_saves_failed_actions_on_name_tags() -> None:
    trusting = learn(NameTags, options=LearnOptions(algo="fast", legality="trust"))
    for rule in ("defer", "defer-until-failure"):
        deferring = learn(NameTags, options=LearnOptions(algo="fast", legality=rule))
        assert deferring.failed_actions < trusting.failed_actions
        assert deferring.physical_actions < trusting.physical_actions


#: Six descriptors over two features: D1=(0, 0), D2=(1, 0), D3=(0, 1), D4=(1, 1), ...
ROWS = tuple((x, y) for y in range(3) for x in range(2))


def test_a_presumption_carries_over_a_feature_seen_not_to_matter_for_that_action() -> None:
    legality = LearnedLegality(ROWS)
    legality.observe(3, "a", changed=True)
    legality.observe(5, "a", changed=False)  # D3 and D5 differ in feature 1 only
    assert not legality.presumed_illegal(6, "a")
    legality.observe(1, "a", changed=False)
    legality.observe(2, "a", changed=False)  # D1 and D2 differ in feature 0 only
    assert legality.presumed_illegal(6, "a")  # as D5, but for feature 0
    assert not legality.presumed_illegal(4, "a") and not legality.presumed_illegal(6, "b")


def test_opposite_legality_one_feature_apart_makes_the_feature_matter_for_good() -> None:
    legality = LearnedLegality(ROWS)
    for descriptor in (1, 2, 5):
        legality.observe(descriptor, "a", changed=False)
    legality.observe(3, "a", changed=False)
    legality.observe(4, "a", changed=True)  # D3 and D4 differ in feature 0 only
    assert not legality.presumed_illegal(6, "a")
    legality.observe(1, "a", changed=False)
    assert not legality.presumed_illegal(6, "a")


def test_without_feature_values_a_presumption_stays_with_its_descriptor() -> None:
    legality = LearnedLegality()
    for descriptor in (1, 2, 5):
        legality.observe(descriptor, "a", changed=False)
    assert not legality.presumed_illegal(6, "a")


def test_feature_legality_saves_hanoi_failed_actions_and_keeps_its_policy() -> None:
    by_descriptor = learn(Hanoi, options=LearnOptions(algo="fast", feature_legality=False))
    by_feature = learn(Hanoi, options=LearnOptions(algo="fast"))
    assert by_feature.failed_actions < by_descriptor.failed_actions
    assert by_feature.physical_actions < by_descriptor.physical_actions
    assert by_feature.policy.entries == by_descriptor.policy.entries
