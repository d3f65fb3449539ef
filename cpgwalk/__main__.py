"""``python -m cpgwalk``: the same command line as the ``cpgwalk`` console script."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
