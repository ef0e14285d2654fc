"""The ``deictic`` command line.

Each sub-command lives in its own module of :mod:`deictic.commands` (listed in
``COMMAND_MODULES``) defining ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``. This module is the one place where failures become messages:
any :class:`~learner.errors.LearnerError` or :class:`~worlds.errors.WorldError`, and
any ``OSError``, ``UnicodeDecodeError`` or ``RecursionError`` on the way in or out,
becomes a one-line ``deictic: error: ...`` on stderr and exit status 2, with no
traceback; a run the robot stops (a failed skill or a perception mismatch on
``--backend mujoco``) becomes ``deictic: error: the robot stopped: ...`` and exit status
1, except in ``evaluate``, which counts that instance as failed and goes on; argparse's
own errors get a "did you mean" for a mistyped choice; the option values no command can
use are refused before any work (:func:`deictic.inputs.check_arguments`); and SIGINT or
SIGTERM ends the run with ``deictic: interrupted; DIR unchanged`` and exit status 130 or
143 (:mod:`deictic.interrupts`, :mod:`deictic.outputs`). The signal handlers are in
place before the commands (NumPy, Gymnasium, the worlds) are imported, so a Ctrl-C
during start-up ends the same way.
"""

from __future__ import annotations

import argparse
import importlib
import re
import signal
import sys
from collections.abc import Sequence
from typing import NoReturn

from deictic import interrupts, outputs
from deictic.commands import COMMAND_MODULES
from learner.errors import LearnerError

EXIT_USAGE = 2


class OneLineErrorParser(argparse.ArgumentParser):
    """An argument parser whose errors are a single line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        """Print ``deictic: error: <message>`` (with a "did you mean") and exit 2."""
        from worlds.errors import did_you_mean

        choice = re.search(r"invalid choice: '(.*)' \(choose from (.*)\)$", message)
        if choice:
            valid = [name.strip(" '") for name in choice.group(2).split(",")]
            message += did_you_mean(choice.group(1), valid)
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
    outputs.CREATED.clear()
    with interrupts.installed():
        return _run(argv)


def _run(argv: Sequence[str] | None) -> int:
    """Parse and run one command, turning every failure into its one line."""
    try:
        from deictic.inputs import check_arguments

        args = build_parser().parse_args(argv)
        check_arguments(args)
        status = int(args.run(args))
        stop = interrupts.received()
        return status if stop is None else interrupted(stop)
    except interrupts.Interrupted as stop:
        return interrupted(stop)
    except (LearnerError, OSError, UnicodeDecodeError, RecursionError) as error:
        stop = interrupts.interruption(error)
        if stop is not None:
            return interrupted(stop)
        return 0 if isinstance(error, BrokenPipeError) else fail(one_line(error))
    except Exception as error:
        from deictic.jobs import robot_errors
        from worlds.errors import WorldError

        stop = interrupts.interruption(error)
        if stop is not None:
            return interrupted(stop)
        if isinstance(error, robot_errors()):
            print(f"deictic: error: the robot stopped: {one_line(error)}", file=sys.stderr)
            return 1
        if not isinstance(error, WorldError):
            raise
        return fail(one_line(error))


def interrupted(stop: interrupts.Interrupted) -> int:
    """Print ``deictic: interrupted; DIR unchanged`` (or complete); return 130 or 143."""
    states = "; ".join(o.state() for o in outputs.CREATED) or "nothing written"
    print(f"deictic: interrupted; {states}", file=sys.stderr)
    return stop.exit_status


def one_line(error: BaseException) -> str:
    """The first line of ``error``'s message, the file named for an ``OSError``."""
    if isinstance(error, OSError) and not isinstance(error, LearnerError):
        where = f" {error.filename!r}" if error.filename else ""
        return f"{error.strerror or error}{where}"
    if isinstance(error, UnicodeDecodeError):
        return f"input is not UTF-8 text ({error.reason} at byte {error.start})"
    if isinstance(error, RecursionError):
        return "input nested too deeply to read"
    return str(error).splitlines()[0] if str(error) else type(error).__name__


def fail(message: str) -> int:
    """Print ``deictic: error: <message>`` (one line) on stderr; return exit status 2."""
    print(f"deictic: error: {message}", file=sys.stderr)
    return EXIT_USAGE


def program() -> NoReturn:
    """The ``deictic`` program: :func:`main` on ``sys.argv``, then exit with its status.

    Once the run has ended, SIGINT and SIGTERM are ignored while the interpreter
    shuts down (the outputs are final; MuJoCo's renderers take a moment to close).
    """
    status = main()
    for number in interrupts.SIGNALS:
        signal.signal(number, signal.SIG_IGN)
    sys.exit(status)


if __name__ == "__main__":
    program()
