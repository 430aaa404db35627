"""The compile's long loops report how far they are, and the reports change nothing."""

from cuecard.compiler.pipeline import compile_corpus
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate


def test_long_steps_report_to_the_end_and_change_nothing():
    corpus = list(simulate(load_scenario("travel-agent"), 60, seed=3))
    calls = []
    with_steps, _ = compile_corpus(corpus, name="p", steps=lambda what, done, total: calls.append((what, done, total)))
    without, _ = compile_corpus(corpus, name="p")
    assert dump(with_steps) == dump(without)
    by_step = {}
    for what, done, total in calls:
        by_step.setdefault(what, []).append((done, total))
    assert any(w.startswith("distances for linkage of ") for w in by_step)
    assert any(w.startswith("distances for the cut of ") for w in by_step)
    assert "replaying the corpus" in by_step
    for what, reports in by_step.items():
        done = [d for d, _ in reports]
        totals = {t for _, t in reports}
        assert len(totals) == 1, what
        (total,) = totals
        # a step may run more than once (one replay per pass): each run counts up to its total
        assert all(0 < d <= total for d in done), what
        assert done[-1] == reports[-1][1], what
    assert by_step["replaying the corpus"][-1] == (60, 60)
