import pytest
from helpers import TRAVEL


@pytest.fixture(scope="session")
def travel_interpreter():
    from cuecard.runtime.interpreter import Interpreter

    return Interpreter.from_file(TRAVEL)
