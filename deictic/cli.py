"""The ``deictic`` command line.

Each sub-command lives in its own module of :mod:`deictic.commands` (listed in
``COMMAND_MODULES``) defining ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``. Any :class:`~learner.errors.LearnerError` or
:class:`~worlds.errors.WorldError` becomes a one-line ``deictic: error: ...`` on
stderr and exit status 2, with no traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from typing import NoReturn

from deictic.commands import COMMAND_MODULES
from learner.errors import LearnerError
from worlds.errors import WorldError

EXIT_USAGE = 2


class OneLineErrorParser(argparse.ArgumentParser):
    """An argument parser whose errors are a single line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        """Print ``deictic: error: <message>`` and exit with status 2."""
        self.exit(EXIT_USAGE, f"deictic: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """Return the parser with every sub-command of :data:`COMMAND_MODULES`."""
    parser = OneLineErrorParser(
        prog="deictic",
        description="Learn and run universal deictic-descriptor task policies (Moore 2018).",
    )
    commands = parser.add_subparsers(
        title="commands", dest="command", metavar="COMMAND", parser_class=OneLineErrorParser
    )
    commands.required = True
    for module_name in COMMAND_MODULES:
        module = importlib.import_module(module_name)
        sub = commands.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(sub)
        sub.set_defaults(run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except (LearnerError, WorldError) as error:
        message = str(error).splitlines()[0] if str(error) else type(error).__name__
        print(f"deictic: error: {message}", file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
