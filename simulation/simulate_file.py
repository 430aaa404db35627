"""``cuecard simulate`` as one library call: a scenario's interactions streamed to a corpus file."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from cuecard.corpus.readers import write_corpus
from cuecard.runtime.errors import ParameterError

from .scenario import load_scenario
from .simulator import Simulator

MAX_WER = 0.6


@dataclass(frozen=True)
class SimulationResult:
    """What :func:`simulate_file` wrote."""

    scenario: str
    interactions: int
    seed: int
    output: str
    seconds: float

    def line(self) -> str:
        return (
            f"wrote {self.interactions} interactions of {self.scenario} (seed {self.seed}) to {self.output} "
            f"in {self.seconds:.1f} s"
        )


def simulate_file(
    scenario: str,
    output: str,
    *,
    n: int | None = None,
    seed: int = 0,
    wer: float | None = None,
    progress: Callable[[int, int], None] | None = None,
    live: str | None = None,
) -> SimulationResult:
    """Simulate ``n`` interactions (default: the scenario's own number) of a scenario file or bundled name.

    ``live``: a rule-set file; the scenario's customers then react turn by turn to what its robot says
    (:mod:`.live`) and the conversations are written, with gold, instead of the scenario's recorded ones.
    ``progress(done, total)`` is called after each interaction.  The file is
    written atomically: an error leaves no partial corpus.
    """
    loaded = load_scenario(scenario)
    n = loaded.interactions if n is None else n
    if n < 1:
        raise ParameterError("-n must be at least 1")
    if wer is not None and not 0.0 <= wer <= MAX_WER:
        raise ParameterError(f"--wer must be between 0 and {MAX_WER}")
    if live is not None:  # closed loop: the scenario's customers talk to the rule set's robot
        from cuecard.runtime.interpreter import Interpreter, Session

        from .live import LiveCustomer

        stream = LiveCustomer(loaded, seed=seed, wer=wer).conversations(Session(Interpreter.from_file(live)), n)
    else:
        stream = Simulator(loaded, seed=seed, wer=wer).interactions(n)
    if progress is not None:
        stream = _reporting(stream, n, progress)
    start = time.perf_counter()
    count = write_corpus(stream, output)
    return SimulationResult(loaded.name, count, seed, output, time.perf_counter() - start)


def _reporting(stream, total, progress):
    for done, interaction in enumerate(stream, start=1):
        yield interaction
        progress(done, total)
