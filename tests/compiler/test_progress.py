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


def test_a_compile_without_its_own_reporter_reports_where_its_caller_sends_them(tmp_path):
    """cuecard eval sends the reports of every fold's compile (and the recurrent baselines' training) to its bars."""
    from cuecard.compiler.progress import reporting
    from cuecard.corpus.readers import write_corpus
    from cuecard.evaluation.offline import evaluate_file

    corpus = list(simulate(load_scenario("travel-agent"), 30, seed=1))
    calls = []
    with reporting(lambda what, done, total: calls.append(what)):
        compile_corpus(corpus, name="p")
    assert "replaying the corpus" in calls
    path = tmp_path / "c.jsonl"
    write_corpus(corpus, str(path))
    calls.clear()
    with reporting(lambda what, done, total: calls.append(what)):
        evaluate_file(str(path), folds=2, conditions=["proposed", "rnn"])
    assert "replaying the corpus" in calls and any(w.startswith("training the RNN") for w in calls)
