"""What every helper script shares at its command line: a bad argument is one line on
stderr, naming the script, and exit status 2, before any work starts."""

import argparse
import sys


class UsageError(Exception):
    """A bad argument: one line on stderr, exit status 2."""


def fail(program, message):
    """Report a usage error in one line and exit with status 2."""
    print(f"{program}: {message}", file=sys.stderr)
    sys.exit(2)


class Parser(argparse.ArgumentParser):
    """argparse, but an unknown or malformed argument is one line, not a usage block."""

    def error(self, message):
        fail(self.prog, f"{message} (see --help)")
