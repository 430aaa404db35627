import sys

from cuecard.cli import main

if __name__ == "__main__":  # not in the processes a local Dask cluster spawns, which import this module again
    sys.exit(main())
