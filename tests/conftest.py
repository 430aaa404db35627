import atexit
import os
import shutil
import tempfile

import pytest
from helpers import TRAVEL

# Every test process and every CLI subprocess it starts share one fresh load cache, never the user's own.
os.environ["CUECARD_CACHE_DIR"] = tempfile.mkdtemp(prefix="cuecard-test-cache-")
atexit.register(shutil.rmtree, os.environ["CUECARD_CACHE_DIR"], ignore_errors=True)


@pytest.fixture(scope="session")
def travel_interpreter():
    from cuecard.runtime.interpreter import Interpreter

    return Interpreter.from_file(TRAVEL)
