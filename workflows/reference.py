"""`python -m workflows.reference make|check|sensitivity SCENE`: the scene references' command.

The same command as ``python -m workflows.checks.reference`` (its module
holds the code); this name is the one the reference issue gives.
"""

import sys

from workflows.checks.reference import main

if __name__ == "__main__":
    sys.exit(main())
