"""The ``drivermodel`` command. Thin: it parses arguments and calls the library.

Each subcommand lives in its own module in this package with ``add_parser(subparsers)``
registering a parser whose ``func`` default takes the parsed ``argparse.Namespace`` and
returns an exit code. Exit codes: 0 ok, 1 a run failed (status recorded), 2 bad input.
"""

from __future__ import annotations

import argparse
import importlib
import re
import sys
from collections.abc import Callable
from typing import Any

from drivermodel.errors import InputError

#: subcommand modules, in the order ``--help`` lists them
SUBCOMMANDS = ("warmup", "run", "plot", "view", "fit", "batch", "report")


class LazyHelpParser(argparse.ArgumentParser):
    """A subcommand's parser whose help may name what only a heavy import knows: the callables
    in ``help_hooks`` (each given the parser) complete it once, just before it is shown. So
    ``drivermodel fit --help`` lists the fittable parameters, and no other command line waits
    seconds for the decision model's import to build it."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.help_hooks: list[Callable[[argparse.ArgumentParser], None]] = []

    def format_help(self) -> str:
        while self.help_hooks:
            self.help_hooks.pop(0)(self)
        return super().format_help()


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="drivermodel",
        description="Traffic-integrated driver behaviour simulator (SUMO + DDM + muscle arm).",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=LazyHelpParser)
    for name in SUBCOMMANDS:
        importlib.import_module(f"drivermodel.cli.{name}").add_parser(sub)
    # the subcommands' descriptions are their module docstrings (reStructuredText for the
    # API docs); a terminal gets plain text
    for action in sub._choices_actions:
        action.help = plain_text(action.help)
    for p in sub.choices.values():
        p.description = plain_text(p.description)
        for action in p._actions:
            action.help = plain_text(action.help)
    return parser


_ROLE = re.compile(r":[a-z]+:`~?([^`]+)`")  # :mod:`x` -> x
_LITERAL = re.compile(r"``(.+?)``|`([^`]+)`", re.S)  # ``x`` or `x` -> x


def plain_text(text: str | None) -> str | None:
    """``text`` without reStructuredText markup (roles, literals), for ``--help``."""
    if text is None:
        return None
    text = _ROLE.sub(r"\1", text)
    return _LITERAL.sub(lambda m: m.group(1) or m.group(2), text)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except InputError as err:
        print(f"drivermodel: error: {err.one_line()}", file=sys.stderr)
        return 2
    except OSError as err:  # e.g. the disk filled up while writing: one line, no traceback
        where = f"{err.filename}: " if getattr(err, "filename", None) else ""
        print(f"drivermodel: error: {where}{err.strerror or err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        import logging

        # a batch's cluster torn down mid-way: its event loop would log the closed
        # connections' errors (tracebacks) as the interpreter exits; one line is enough
        for name in ("asyncio", "distributed", "tornado"):
            logging.getLogger(name).setLevel(logging.CRITICAL + 1)
        print("drivermodel: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
