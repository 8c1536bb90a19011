"""Run the ``rubberfric`` command line as ``python -m rubberfric_ros.cli``."""

import sys

from rubberfric_ros.cli import main

sys.exit(main())
