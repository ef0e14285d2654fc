"""Sub-commands of the ``deictic`` CLI, one module each (see :mod:`learner.cli`)."""

COMMAND_MODULES: tuple[str, ...] = (
    "learner.commands.worlds",
    "learner.commands.show",
    "learner.commands.count",
    "learner.commands.evaluate",
    "learner.commands.learn",
    "learner.commands.reproduce",
    "learner.commands.render",
    "learner.commands.bench",
    "learner.commands.baseline",
)
