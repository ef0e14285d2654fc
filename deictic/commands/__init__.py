"""Sub-commands of the ``deictic`` CLI, one module each (see :mod:`deictic.cli`)."""

COMMAND_MODULES: tuple[str, ...] = (
    "deictic.commands.worlds",
    "deictic.commands.show",
    "deictic.commands.count",
    "deictic.commands.evaluate",
    "deictic.commands.learn",
    "deictic.commands.imitate",
    "deictic.commands.reproduce",
    "deictic.commands.render",
    "deictic.commands.bench",
    "deictic.commands.baseline",
    "deictic.commands.faults",
)
