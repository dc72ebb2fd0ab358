"""`python3 -m whipple ARGS`: the `whipple` program built and installed with this package,
run with ARGS in place of this process (its output, exit status and signals its own;
docs/python.md, "The command")."""

import os
import sys

from whipple._program import PROGRAM


def main():
    program = os.path.join(os.path.dirname(os.path.abspath(__file__)), PROGRAM)
    if not os.access(program, os.X_OK):
        sys.stderr.write(f"whipple: the whipple program is not at {program} (installed with the package)\n")
        sys.exit(2)
    os.execv(program, [program, *sys.argv[1:]])


if __name__ == "__main__":
    main()
