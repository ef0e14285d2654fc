"""The learner's options: defaults and validation."""

from __future__ import annotations

import pytest

from learner.errors import UsageError
from learner.options import LearnOptions


def test_the_defaults_are_the_documented_ones() -> None:
    options = LearnOptions()
    assert (options.algo, options.max_size, options.max_subpolicies) == ("memory", None, 2)
    assert (options.action_seconds, options.episode_seconds, options.mental_cost) == (1, 10, 0)
    assert options.subpolicy_deepening and options.deepen_max_size
    assert options.deepen_from is None and options.deepening == "restart"
    assert options.tie_rule == "coverage" and options.candidate_order == "actions-first"


def test_memory_and_undo_follow_from_the_algorithm() -> None:
    assert not LearnOptions(algo="basic").uses_memory
    assert LearnOptions(algo="memory").uses_memory and not LearnOptions(algo="memory").uses_undo
    assert LearnOptions(algo="reversing").uses_undo


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("algo", "greedy", "unknown algorithm 'greedy'; valid: basic, memory, reversing"),
        ("max_size", 0, "max_size 0 must be a positive number of entries"),
        ("max_subpolicies", -1, "max_subpolicies -1 must be 0 or more"),
        ("candidate_order", "random", "unknown candidate order 'random'"),
        ("deepening", "sideways", "unknown deepening 'sideways'"),
        ("deepen_from", 0, "deepen_from 0 must be a positive size"),
        ("tie_rule", "coin", "unknown tie rule 'coin'"),
        ("episode_seconds", -1.0, "episode_seconds -1.0 must be a finite number, 0 or more"),
        ("action_seconds", float("nan"), "action_seconds nan must be a finite number"),
        ("episode_seconds", float("inf"), "episode_seconds inf must be a finite number"),
    ],
)
def test_a_bad_option_is_refused_with_a_message_naming_it(
    field: str, value: object, message: str
) -> None:
    with pytest.raises(UsageError, match=message.replace("(", r"\(")):
        LearnOptions(**{field: value})


def test_the_fast_options_have_their_documented_defaults_and_act_only_with_fast() -> None:
    options = LearnOptions()
    assert (options.legality, options.anytime) == ("defer-until-failure", "calibrated")
    assert options.feature_legality
    assert options.share_physical_parts and options.reset_when_cheaper
    assert not options.shares_physical_parts and options.resets_when_cheaper
    assert not LearnOptions(algo="reversing").resets_when_cheaper
    fast = LearnOptions(algo="fast")
    assert fast.uses_undo and fast.shares_physical_parts and fast.resets_when_cheaper
    assert not LearnOptions(algo="fast", reset_when_cheaper=False).resets_when_cheaper


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("legality", "guess", "unknown legality rule 'guess'; valid: trust, defer"),
        ("anytime", "soon", "unknown anytime mode 'soon'; valid: off, replay"),
    ],
)
def test_a_bad_fast_option_is_refused_naming_the_valid_ones(
    field: str, value: object, message: str
) -> None:
    with pytest.raises(UsageError, match=message):
        LearnOptions(**{field: value})
