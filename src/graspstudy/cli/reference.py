"""docs/commands.md: every subcommand's ``--help``, generated (``make docs``)."""

from __future__ import annotations

import argparse

from .registry import build_parser


def command_reference() -> str:
    """docs/commands.md: every subcommand's ``--help``, generated (``make docs``)."""
    import os

    os.environ["COLUMNS"] = "100"  # argparse wraps at the terminal's width: fix it
    parser = build_parser()
    parser.prog = "graspstudy"
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    parts = [
        "# Command reference\n",
        "Generated from `graspstudy --help` (`make docs`); each subcommand is one stage of the\n"
        "workflow, run by its rule and runnable by hand.\n",
        "```text\n" + parser.format_help().rstrip() + "\n```\n",
    ]
    for name, sub in action.choices.items():
        parts.append(f"## {name}\n")
        parts.append("```text\n" + sub.format_help().rstrip() + "\n```\n")
    return "\n".join(parts)
