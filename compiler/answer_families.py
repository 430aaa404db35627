"""Answers that are one template with other values (``CompileParams.answer_families``).

On a real service the agent's reply carries what a database said: "It will be
Sunny all day on Tuesday in Detroit, with temperatures of around 30 degrees"
and "It will be Raining all day on Sunday in Chicago, ... 28 degrees" are one
answer to "what's the weather in ...", but speech clustering, which reads
words, makes a dozen actions of them, each seen once or twice after a
customer action.  Counted one by one, any rarer reply that is said in one way
("for what location would you like the weather?", twice) outnumbers each of
them, and the rule says it.

A family is a set of agent actions whose typical utterances are the same
template: as sequences of words, at most ``max_distance`` of the words
substituted, inserted or deleted (the values), and long enough to have a
template (``MIN_WORDS``).  A rule is then chosen among families by their
summed counts and says the family's member said most there
(:func:`..replay.decide`: the rules without a topic and those after an
agent action, and the topics' rules where they are argmax rules; a topic's
rule the reply model chooses, the default, is left to it).  Two actions
of different topics are never one family: a topic's answers differ in
their values because the topics do ("that is 1200 pounds" in london, "that
is 900 pounds" in paris), and the topic rules choose among them.
"""

from __future__ import annotations

from rapidfuzz.distance import Levenshtein

from cuecard.runtime.text import tokens

MIN_WORDS = 5  # "it is open" / "it is closed" differ in one word of three, and in meaning


def answer_families(actions, topic_of: dict, max_distance: float) -> dict[str, str]:
    """Agent action id -> the id of its family's first action, for those in a family of two or more.

    ``actions``: the agent actions (:class:`~cuecard.runtime.model.Action`), in the order the first of a family
    names it; ``topic_of``: action id -> the topic it is a member of (a family stays within one topic, or none).
    """
    words = []
    for action in actions:
        if action.motion is not None:
            continue
        said = tokens(action.says or "")
        if len(said) >= MIN_WORDS:
            words.append((action, said))
    parent = list(range(len(words)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, (a, wa) in enumerate(words):
        for j in range(i + 1, len(words)):
            b, wb = words[j]
            if (
                a.location != b.location
                or topic_of.get(a.id) != topic_of.get(b.id)
                or abs(len(wa) - len(wb)) > max_distance * max(len(wa), len(wb))
            ):
                continue
            if Levenshtein.normalized_distance(wa, wb, score_cutoff=max_distance) <= max_distance:
                ri, rj = root(i), root(j)
                if ri != rj:
                    parent[max(ri, rj)] = min(ri, rj)
    members: dict[int, list[str]] = {}
    for i, (action, _) in enumerate(words):
        members.setdefault(root(i), []).append(action.id)
    return {aid: ids[0] for ids in members.values() if len(ids) > 1 for aid in ids}
