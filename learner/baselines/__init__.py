"""Value-based baselines of the seed: tabular Q-learning and R-max (sections 5.2.6 ff.).

Both learn over a world's *propositional* features (a Markov description of the
configuration, ``World.propositional``), on one fixed instance environment and its
set of start configurations, with the seed's reward: -cost per action and +10 on
completion (5.2.6). :mod:`learner.baselines.protocol` trains until the greedy policy
solves every start configuration; :mod:`deictic.baseline_runs` writes the
``stats.json`` of ``deictic learn``.
"""

#: The baselines' algorithm names (the deictic learners': :data:`learner.options.ALGORITHMS`).
BASELINES: tuple[str, ...] = ("qlearning", "rmax")
