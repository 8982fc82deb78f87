"""The ``graspstudy`` command line: one subcommand per workflow stage.

Each subcommand is its handler with its arguments declared just above it; the handlers
only read inputs, call the library and write outputs. Every stage validates its inputs
first and writes its outputs atomically; a bad input ends with one line
``graspstudy STAGE: error: ...`` and exit status 2.
"""

# each section registers its subcommands, in the order --help lists them
from . import engines, labels, learning, objects, reports  # noqa: F401
from .reference import command_reference
from .registry import COMMANDS, build_parser, main

__all__ = ["COMMANDS", "build_parser", "command_reference", "main"]
