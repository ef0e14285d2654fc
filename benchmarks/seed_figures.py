"""The seed's learning-cost tables, as data: the only figures typed in from the seed.

Chapter 5 prints physical actions, episodes and the training metric in days (1 s per
physical action, 10 s per episode set-up, section 5.1); chapter 6 prints the memory
and reversing learners' metric in minutes (Tables 6.1-6.5), converted here to days
(minutes / 1440). ``None`` is a figure the seed does not give (or gives garbled:
Table 6.2 repeats the action counts in the carry row's episode cell).
"""

from __future__ import annotations

from dataclasses import dataclass

MINUTES_PER_DAY = 1440.0


@dataclass(frozen=True)
class SeedFigures:
    """One column of a seed table.

    Attributes:
        actions: Physical actions during learning.
        episodes: Training episodes.
        days: The training metric in days.
    """

    actions: int | None = None
    episodes: int | None = None
    days: float | None = None


@dataclass(frozen=True)
class Column:
    """One learner column of a seed table and how to regenerate it.

    Attributes:
        title: The column's heading, after the seed.
        algo: ``qlearning``, ``rmax`` (baselines) or ``basic``, ``memory``,
            ``reversing`` (the deictic learner).
        variant: The baseline variant, or the world's variant for the deictic learner
            (``None``: the default).
        seed: The seed's figures.
        examples: Deictic learner only: ``"training"`` (the world's training
            examples) or ``"figure-5.1"`` (the six-tag instance alone).
    """

    title: str
    algo: str
    variant: str | None
    seed: SeedFigures
    examples: str = "training"


@dataclass(frozen=True)
class Table:
    """A seed table: its name, the task, the world and its columns."""

    name: str
    task: str
    world: str
    columns: tuple[Column, ...]


def _minutes(minutes: float) -> float:
    return minutes / MINUTES_PER_DAY


TABLES: tuple[Table, ...] = (
    Table(
        "Section 1.1.6",
        "go to charging tile (two rooms, 792 starts)",
        "two_rooms",
        (
            # The seed gives 32,736 actions and 922 episodes ("about 9 hours", actions only).
            Column("Q-learning", "qlearning", None, SeedFigures(32736, 922)),
            Column("R-max", "rmax", None, SeedFigures()),
            # 1015 actions, "about 17 minutes" (actions only); episodes not given.
            Column("Deictic basic", "basic", None, SeedFigures(1015)),
            Column("Deictic memory", "memory", None, SeedFigures()),
            Column("Deictic reversing", "reversing", None, SeedFigures()),
        ),
    ),
    Table(
        "Table 5.6",
        "alphabetize 6 name tags",
        "name_tags",
        (
            Column("Q-learning (6 tags)", "qlearning", None, SeedFigures(9191263, 32446, 110)),
            Column("R-max (6 tags)", "rmax", None, SeedFigures(799369, 750, 9.34)),
            Column("Deictic basic, small examples", "basic", None, SeedFigures(12474, 2094, 0.39)),
            Column(
                "Deictic basic (6 tags)",
                "basic",
                None,
                SeedFigures(70322, 8230, 1.77),
                examples="figure-5.1",
            ),
            Column("Deictic memory", "memory", None, SeedFigures(341, 37, _minutes(11.9))),
            Column("Deictic reversing", "reversing", None, SeedFigures(days=_minutes(6.2))),
        ),
    ),
    Table(
        "Table 5.13",
        "stack A on B (all 5- and 6-block starts)",
        "blocks",
        (
            Column(
                "Q-learning, VS moves", "qlearning", "sticker", SeedFigures(2019895, 385551, 68)
            ),
            Column("R-max, VS moves", "rmax", "sticker", SeedFigures(512626, 65762, 13.5)),
            Column("Deictic basic", "basic", None, SeedFigures(22583, 9777, 1.39)),
            Column("Q-learning, MOV.X.Y", "qlearning", "mov", SeedFigures(128811, 4230, 1.98)),
            Column("R-max, MOV.X.Y", "rmax", "mov", SeedFigures(157638, 4845, 2.39)),
            Column("Deictic memory", "memory", None, SeedFigures(1068, 444, _minutes(91.8))),
            # Section 6.4: "reduces the episodes from 444 to 11".
            Column("Deictic reversing", "reversing", None, SeedFigures(None, 11, _minutes(25.7))),
        ),
    ),
    Table(
        "Table 5.18",
        "pick up the green box (5 boxes, 3 colours)",
        "green_box",
        (
            Column("Q-learning", "qlearning", None, SeedFigures(8860357, 1239840, 246)),
            Column("R-max", "rmax", None, SeedFigures(402673, 24319, 7.48)),
            Column("Deictic basic", "basic", None, SeedFigures(14939, 3004, 0.52)),
            Column("Deictic memory", "memory", None, SeedFigures(980, 127, _minutes(19.2))),
            Column("Deictic reversing", "reversing", None, SeedFigures(days=_minutes(10.7))),
        ),
    ),
    Table(
        "Table 5.23",
        "add binary numbers",
        "binary_add",
        (
            Column("Q-learning (4-bit)", "qlearning", "4-bit", SeedFigures(4159986, 125440, 62.7)),
            Column("R-max (4-bit)", "rmax", "4-bit", SeedFigures(1808754, 47904, 26.5)),
            Column("R-max (2-bit)", "rmax", "2-bit", SeedFigures(5686, 255, 0.0953)),
            Column("Deictic basic (compound)", "basic", "compound", SeedFigures(1222, 324, 0.0516)),
            Column("Deictic basic (carry)", "basic", "carry", SeedFigures(1727, 364, 0.0621)),
            Column(
                "Deictic memory (compound)",
                "memory",
                "compound",
                SeedFigures(298, 70, _minutes(16.6)),
            ),
            Column(
                "Deictic memory (carry)", "memory", "carry", SeedFigures(535, None, _minutes(25.4))
            ),
            Column(
                "Deictic reversing (compound)",
                "reversing",
                "compound",
                SeedFigures(days=_minutes(7.7)),
            ),
            Column(
                "Deictic reversing (carry)", "reversing", "carry", SeedFigures(days=_minutes(11.5))
            ),
        ),
    ),
    Table(
        "Table 5.27",
        "navigate rooms with keyed doors (Figure 5.9)",
        "keyed_rooms",
        (
            Column("Q-learning", "qlearning", None, SeedFigures(10508649, 16749, 124)),
            Column("R-max", "rmax", None, SeedFigures(1204321, 2794, 14.3)),
            # Table 6.1/6.2 give 83,681 actions and 4,018 episodes for the same learner.
            Column("Deictic basic", "basic", None, SeedFigures(74945, 3698, 1.30)),
            Column("Deictic memory", "memory", None, SeedFigures(6973, 334, _minutes(191))),
            Column("Deictic reversing", "reversing", None, SeedFigures(days=_minutes(125))),
        ),
    ),
    Table(
        "Table 5.33",
        "move a size-ordered stack of boxes (3, 4, 5 and 6 boxes)",
        "hanoi",
        (
            Column("Q-learning", "qlearning", None, SeedFigures(135203, 330, 1.6)),
            Column("R-max", "rmax", None, SeedFigures(12848, 49, 0.15)),
            Column("Deictic basic", "basic", None, SeedFigures(256, 58, 0.0097)),
            Column("Deictic memory", "memory", None, SeedFigures(136, 14, _minutes(4.6))),
            Column("Deictic reversing", "reversing", None, SeedFigures(days=_minutes(3.5))),
        ),
    ),
    Table(
        "Section 5.8.5",
        "inspect box contents (hidden state)",
        "inspect",
        (
            Column("Q-learning", "qlearning", None, SeedFigures()),
            Column("R-max", "rmax", None, SeedFigures()),
            Column("Deictic basic", "basic", None, SeedFigures(6416, 2255, _minutes(483))),
            Column("Deictic memory", "memory", None, SeedFigures(84, 16, _minutes(4.07))),
            Column("Deictic reversing", "reversing", None, SeedFigures(days=_minutes(2.1))),
        ),
    ),
)
