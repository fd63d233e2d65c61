"""ctest's entry to the Python tests: exits 77 (ctest: skipped) when pytest or numpy is missing."""
import os
import sys

try:
    import numpy  # noqa: F401
    import pytest
except ImportError as missing:
    print(f"SKIPPED: {missing.name} is not installed (scripts/install-deps.sh installs python3-pytest and python3-numpy)")
    sys.exit(77)

here = os.path.dirname(os.path.abspath(__file__))
# No cache folder and no __pycache__: the tests run from ctest and must leave the source tree as it was.
sys.dont_write_bytecode = True
sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", "--rootdir", here, here]))
