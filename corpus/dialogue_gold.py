"""Gold for imported dialogues, from the corpus's own labels: what each agent turn carries, what each customer
turn needed, and which customer turns are ambiguous.

Real corpora label the agent's side (STAR: the wizard's action label;
CamRest676: the system's dialogue acts) and sometimes the customer's
(CamRest676: the user's dialogue acts).  The evaluation judges an answer by
the gold the simulators write (:mod:`cuecard.evaluation.judge`), so an
importer maps the labels into that form:

- an agent turn ``carries`` ``{"act": label}`` (the first labelled message
  of the turn; ``acts`` lists them all when the agent sent several);
- a customer turn ``needs`` ``{"acts": [...]}``: the labels of what the
  agent answered in the recorded dialogue.  An answer is right when it
  carries one of them: the next agent action right when its gold matches
  what followed.  A customer turn the agent answered only with unlabelled
  messages (free text) has no ``needs`` and is not judged;
- a customer turn is ``ambiguous`` when the same customer action is
  answered differently depending on what came before.  Its action is the
  customer's own label where the corpus has one, else its normalised words
  (so that "yes", "no", "okay" count); its context the preceding agent
  label.  An action is ambiguous when at least two contexts (each seen
  :data:`MIN_CONTEXT` times) have different majority answers, each holding at
  least half of its context, and knowing the context raises the share of
  its occurrences the majority answer gets by at least
  :data:`MIN_GAIN`: the thesis's ambiguity (one question, an answer per
  topic) read off the corpus instead of a scenario, and not mere label noise.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass, field

from cuecard.runtime.text import normalised

from .model import Interaction, Turn

MIN_CONTEXT = 3  # occurrences of a customer action after one preceding agent label before its answer there counts
MIN_GAIN = 0.2  # how much better the context must predict the answer than the action alone
START = "<start>"  # the context of a dialogue's first customer turn
FREE = "<free text>"  # the context after an agent turn with no label


def acts_label(acts: dict) -> str:
    """Dialogue acts ``{"inform": [["area", "south"], ...], "request": ...}`` as ``inform(area)+request(...)``.

    Act types in order, each with its slot names; slot *values* are left out (a database's values: an answer
    naming another restaurant is the same act).  An act whose value is not a list of [slot, value] pairs is its
    type alone.
    """
    parts = []
    for act in sorted(acts, key=str):
        pairs = acts[act]
        named = isinstance(pairs, list) and all(isinstance(p, list) and p and isinstance(p[0], str) for p in pairs)
        slots = sorted({p[0] for p in pairs if p[0] not in ("none", "")}) if named else []
        parts.append(f"{act}({','.join(slots)})" if slots else str(act))
    return "+".join(parts)


def label_of(value) -> str | None:
    """A label column's value as one label: a plain value as written, a list of them joined (``inform+request``),
    an object of dialogue acts as :func:`acts_label` writes it; None for no label.

    Raises ValueError for other shapes (a list holding objects).
    """
    if value in (None, "", [], {}):
        return None
    if isinstance(value, dict):
        return acts_label(value)
    if isinstance(value, list):
        if any(isinstance(v, (dict, list)) for v in value):
            raise ValueError("a label is a plain value, a list of plain values or an object of act -> [slot, value]")
        return "+".join(sorted({str(v) for v in value if v not in (None, "")})) or None
    return str(value)


@dataclass
class Message:
    """One message of a source dialogue, before turns are formed: who, what, and its label if any."""

    speaker: str
    text: str | None
    label: str | None = None
    location: str | None = None


@dataclass
class SourceDialogue:
    """A dialogue as an importer read it: its messages in order, and its interaction-level gold."""

    id: str
    messages: list[Message]
    gold: dict = field(default_factory=dict)
    source: tuple[str, int] | None = None


def normalise_text(text: str | None) -> str | None:
    """Whitespace (tabs, newlines, runs of spaces) as single spaces; an empty text is no text."""
    if text is None:
        return None
    text = " ".join(text.split())
    return text or None


@dataclass
class _Turn:
    speaker: str
    texts: list
    labels: list
    location: str | None


def _turns(dialogue: SourceDialogue) -> list[_Turn]:
    """Consecutive messages of one speaker as one turn (their texts joined, their labels kept in order)."""
    turns: list[_Turn] = []
    for m in dialogue.messages:
        text = normalise_text(m.text)
        if turns and turns[-1].speaker == m.speaker:
            last = turns[-1]
            if text:
                last.texts.append(text)
            if m.label:
                last.labels.append(m.label)
            last.location = m.location or last.location
        else:
            turns.append(_Turn(m.speaker, [text] if text else [], [m.label] if m.label else [], m.location))
    return turns


def _customer_key(turn: _Turn) -> str | None:
    if turn.labels:
        return turn.labels[0]
    words = normalised(" ".join(turn.texts)) if turn.texts else ""
    return words or None  # "Yes." and "yes" are one action


def _contexts(turns: list[_Turn]):
    """(customer turn index, its action, the preceding agent label, the answer's first label) per judged turn."""
    for i, turn in enumerate(turns):
        if turn.speaker != "customer" or i + 1 >= len(turns) or not turns[i + 1].labels:
            continue
        before = START
        if i > 0:
            before = turns[i - 1].labels[0] if turns[i - 1].labels else FREE
        yield i, _customer_key(turn), before, turns[i + 1].labels[0]


def ambiguous_actions(dialogues: list[SourceDialogue]) -> set[str]:
    """The customer actions whose majority answer differs with the preceding agent label (see the module)."""
    answers: dict[str, dict[str, Counter]] = defaultdict(lambda: defaultdict(Counter))
    for dialogue in dialogues:
        for _, key, before, answer in _contexts(_turns(dialogue)):
            if key is not None:
                answers[key][before][answer] += 1
    out = set()
    for key, by_context in answers.items():
        overall: Counter = Counter()
        for counter in by_context.values():
            overall.update(counter)
        counted = [c for c in by_context.values() if sum(c.values()) >= MIN_CONTEXT]
        n = sum(sum(c.values()) for c in counted)
        if len(counted) < 2:
            continue
        firm = set()  # the contexts' majority answers, where one holds at least half of its context
        for counter in counted:
            answer, times = max(counter.items(), key=lambda kv: (kv[1], kv[0]))
            if 2 * times >= sum(counter.values()):
                firm.add(answer)
        with_context = sum(max(c.values()) for c in counted) / n
        without = sum(c[overall.most_common(1)[0][0]] for c in counted) / n
        if len(firm) > 1 and with_context - without >= MIN_GAIN:
            out.add(key)
    return out


def with_gold(dialogue: SourceDialogue, ambiguous: set[str]) -> Interaction:
    """The dialogue as an interaction whose turns carry the gold described in the module."""
    turns = _turns(dialogue)
    out = []
    for i, turn in enumerate(turns):
        gold: dict = {}
        if turn.speaker == "agent" and turn.labels:
            gold["carries"] = {"act": turn.labels[0]}
            if len(turn.labels) > 1:
                gold["carries"]["acts"] = list(dict.fromkeys(turn.labels))
        elif turn.speaker == "customer":
            if turn.labels:
                gold["intent"] = turn.labels[0]
            following = turns[i + 1].labels if i + 1 < len(turns) and turns[i + 1].speaker == "agent" else []
            if following:
                gold["needs"] = {"acts": list(dict.fromkeys(following))}
                gold["ambiguous"] = _customer_key(turn) in ambiguous
        text = " ".join(turn.texts) if turn.texts else None
        out.append(Turn(turn.speaker, text, turn.location, (), gold or None))
    return Interaction(dialogue.id, tuple(out), dialogue.gold or None, dialogue.source)
