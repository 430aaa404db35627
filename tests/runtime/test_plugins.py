import hashlib

import pytest

from cuecard.runtime import plugins
from cuecard.runtime.errors import PluginError
from cuecard.runtime.interpreter import Interpreter, Session, Turn
from cuecard.runtime.loader import loads
from cuecard.runtime.plugins import BUILTIN_SCORERS, ConstantScorer, ObservedTurn, Scorer, get_scorer, load_scorers


@pytest.mark.parametrize("kind", sorted(BUILTIN_SCORERS))
def test_scorer_conformance(kind):
    cls = get_scorer(kind)
    scorer = cls()
    assert not hasattr(scorer, "fitted_")  # __init__ only stores parameters
    with pytest.raises(PluginError, match="not fitted"):
        scorer.start()
    assert scorer.fit(None) is scorer
    memory = scorer.start()
    turn = ObservedTurn(1, None, "hello", None, None, None)
    after = scorer.observe(memory, turn)
    assert scorer.observe(memory, turn) == after  # a memory is a value: observing twice from it gives the same
    scores = scorer.score(after, ("a", "b"))
    assert len(scores) == 2 and all(0.0 <= s <= 1.0 for s in scores)
    assert all(isinstance(line, str) for line in scorer.describe(after))


def test_fit_validates_parameters():
    with pytest.raises(PluginError):
        ConstantScorer(value=2.0).fit()


def test_unknown_kind_lists_known_ones():
    with pytest.raises(PluginError, match="known kinds: constant, curiosity-mlp, memory-gru"):
        get_scorer("memroy-gru")


def _ruleset(tmp_path, sha):
    text = f"""cuecard: 1
name: p
actions:
  hello: {{role: customer, says: hello}}
  hi: {{role: agent, says: hi}}
rules:
  - IF customer hello THEN say hi
plugins:
  - {{kind: constant, path: weights.bin, sha256: "{sha}", options: {{value: 0.5}}}}
"""
    path = tmp_path / "rules.yaml"
    path.write_text(text)
    from cuecard.runtime.loader import load

    return load(path)


def test_plugin_file_checksum(tmp_path):
    (tmp_path / "weights.bin").write_bytes(b"weights")
    good = hashlib.sha256(b"weights").hexdigest()
    ((plugin, scorer),) = load_scorers(_ruleset(tmp_path, good))
    assert scorer.score(scorer.start(), ("hi",)) == [0.5]
    with pytest.raises(PluginError, match="fails its checksum"):
        load_scorers(_ruleset(tmp_path, "0" * 64))
    (tmp_path / "weights.bin").unlink()
    with pytest.raises(PluginError, match="not found"):
        load_scorers(_ruleset(tmp_path, good))


class _RemembersTravel(Scorer):
    """Remembers whether the customer ever said 'travel'; prefers the travel answer once they have."""

    kind = "remembers-travel"

    def fit(self, path=None, ruleset=None):
        self.fitted_ = True
        return self

    def start(self):
        return frozenset()

    def observe(self, memory, turn):
        words = set((turn.customer_text or "").split())
        return memory | {turn.turn} if "travel" in words else memory

    def score(self, memory, candidates):
        return [1.0 if (c == "suits_travel") == bool(memory) else 0.01 for c in candidates]

    def describe(self, memory):
        return tuple(f"the customer said 'travel' at turn {t}" for t in sorted(memory))


MEMORY = """cuecard: 1
name: memory
actions:
  travel: {role: customer, says: i travel a lot, examples: [i travel a lot, i often travel]}
  light: {role: customer, says: is it light, examples: [is it light, is this one light]}
  ok: {role: agent, says: okay}
  it_is_light: {role: agent, says: yes it is light}
  suits_travel: {role: agent, says: yes it is light which makes it good for travel}
rules:
  - IF customer travel THEN say ok
  - rule: IF customer light THEN say it_is_light
    probability: 0.8
    alternatives: {suits_travel: 0.2}
"""


def _memory_interpreter():
    plugin = type("P", (), {"kind": "remembers-travel", "weight": 1.0})()
    return Interpreter(loads(MEMORY), scorers=[(plugin, _RemembersTravel().fit())])


def test_a_stateful_scorer_remembers_within_a_conversation_only():
    interpreter = _memory_interpreter()
    first, second = Session(interpreter), Session(interpreter)
    first.say("i travel a lot")
    assert second.say("is it light").action == "it_is_light"  # the other conversation's memory is not this one's
    decision = first.say("is it light")
    assert decision.action == "suits_travel"
    assert decision.trace.plugin_notes == (("remembers-travel", ("the customer said 'travel' at turn 1",)),)
    first.reset()
    assert first.say("is it light").action == "it_is_light"


def test_a_step_leaves_the_state_it_started_from_as_it_was():
    interpreter = _memory_interpreter()
    start = interpreter.initial_state()
    told, _ = interpreter.step(start, Turn("i travel a lot"))
    _, from_start = interpreter.step(start, Turn("is it light"))
    _, from_told = interpreter.step(told, Turn("is it light"))
    assert (from_start.action, from_told.action) == ("it_is_light", "suits_travel")


def test_the_constant_scorer_observes_each_turn_once():
    plugin = type("P", (), {"kind": "constant", "weight": 1.0})()
    session = Session(Interpreter(loads(MEMORY), scorers=[(plugin, ConstantScorer().fit())]))
    for _ in range(3):
        decision = session.say("is it light")
    assert decision.trace.plugin_notes == (("constant", ("has seen 3 turns of this conversation",)),)


def test_an_entry_point_that_is_no_scorer_is_refused(monkeypatch):
    class _EntryPoint:
        name, value = "not-a-scorer", "somewhere:thing"

        def load(self):
            return object

    monkeypatch.setattr(plugins, "entry_points", lambda group: [_EntryPoint()])
    with pytest.raises(PluginError, match="not a cuecard.Scorer subclass"):
        get_scorer("not-a-scorer")
