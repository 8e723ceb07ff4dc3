"""``python -m matgrasp.batch INPUTS... -o OUT_DIR``: the same as ``matgrasp batch``."""

import sys

from matgrasp.batch.command import main

sys.exit(main(["batch", *sys.argv[1:]]))
