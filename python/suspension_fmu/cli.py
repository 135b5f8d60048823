"""`suspension-campaign`: a campaign from the command line (see --help)."""

import sys


def main(argv=None):
    from ._campaign_cli import main as run

    return run(sys.argv[1:] if argv is None else argv)
