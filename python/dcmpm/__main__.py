"""python3 -m dcmpm plot RESULTS [--output DIR] [--field NAME]"""

import argparse
import os
import sys

from .results import Results
from .plots import standard_figures


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m dcmpm",
        description="Plots of a dcmpm output directory: energies, momentum, "
                    "small-mass nodes, the probe and the last configuration.")
    commands = parser.add_subparsers(dest="command", required=True)
    plot = commands.add_parser("plot", help="write the standard figures (PNG)")
    plot.add_argument("results", help="the output directory of a run")
    plot.add_argument("--output", help="where the figures go (default: RESULTS/figures)")
    plot.add_argument("--field", default="velocity",
                      help="the particle field that colours the configuration")
    arguments = parser.parse_args(argv)
    try:
        results = Results(arguments.results)
        output = arguments.output or os.path.join(arguments.results, "figures")
        for path in standard_figures(results, output, arguments.field):
            print(path)
    except (FileNotFoundError, KeyError) as error:
        print("python3 -m dcmpm: error: %s" % error, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
