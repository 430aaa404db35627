"""The automatic judge: is the agent's answer the one the customer's turn needed?

The thesis's judge marked an answer correct when it "provided the correct
information" or, for a turn that asked for nothing, was socially
appropriate.  The simulators write both sides of that into gold: a customer
turn's ``needs`` (a product and attribute for a question; acceptable acts,
perhaps of one product, otherwise) and an agent turn's ``carries`` (its act,
product, attribute).  A predicted agent *action* is a speech cluster, not one
utterance, so what it carries is the majority ``carries`` of the training
utterances in that cluster (:class:`ActionInformation`).  Memory phrases
("... which makes it suitable for travel") are judged only where asked
(``memory=True``, chapter 2's evaluation, :func:`is_correct_with_memory`).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from cuecard.compiler.state import WAIT, speech_id

YIELD = "yield"


@dataclass(frozen=True)
class Information:
    """What an agent action tells the customer."""

    act: str
    product: str | None = None
    attribute: str | None = None
    memory: str | None = None  # the customer type a memory phrase speaks to (judged with memory=True only)


SILENT = Information(YIELD)  # saying nothing (a yield, or no rule at all)


def carried(gold: dict | None, *, memory: bool = False) -> Information | None:
    """The information an agent turn's gold says it carries (with its memory phrase's type, if ``memory``)."""
    carries = (gold or {}).get("carries")
    if not carries:
        return None
    remembered = carries.get("memory") if memory else None
    return Information(carries.get("act", ""), carries.get("product"), carries.get("attribute"), remembered)


def is_correct(needs: dict, answer: Information | None) -> bool:
    """Whether ``answer`` gives what a customer turn with gold ``needs`` asked for."""
    answer = answer or SILENT
    if needs.get("attribute"):
        return answer.product == needs.get("product") and answer.attribute == needs["attribute"]
    acts = needs.get("acts") or ()
    if answer.act not in acts:
        return False
    return not needs.get("product") or answer.product == needs["product"]


def is_correct_with_memory(needs: dict, answer: Information | None, reply: Information | None, known: set) -> bool:
    """Chapter 2's judge: right information, and a memory phrase exactly where the recorded agent used one.

    ``reply`` is what the recorded agent's reply carried: where it spoke to
    the customer's type (a customer-type-memory-dependent turn, section
    2.6.3), the answer must speak to the same type; elsewhere an answer may
    speak only to a type the customer has stated (``known``, the gold
    memory labels set by then) -- a phrase for another type is the "speech
    did not match the customer type" error of section 2.6.5.
    """
    answer = answer or SILENT
    if not is_correct(needs, answer):
        return False
    if reply is not None and reply.memory:
        return answer.memory == reply.memory
    return answer.memory is None or answer.memory in known


class ActionInformation:
    """Agent action id -> the majority information of its training utterances."""

    def __init__(self, table: dict[str, Information], *, located: bool = False):
        self.table = dict(table)
        self.located = located

    @classmethod
    def from_members(cls, members, *, memory: bool = False, located: bool = False) -> ActionInformation:
        """``members``: (agent action id, agent turn gold) for every clustered training utterance.

        ``located``: the ids are located agent actions (``..-at-sony``), each with its own majority: where the
        agent stands says which product "it is light" is about.  An id never seen falls back to its speech action.
        """
        votes: dict[str, Counter] = {}
        for action, gold in members:
            info = carried(gold, memory=memory)
            if info is not None:
                votes.setdefault(action, Counter())[info] += 1
        if located:
            for action, counter in list(votes.items()):
                votes.setdefault(speech_id(action), Counter()).update(counter)
        table = {a: max(c.items(), key=lambda kv: (kv[1], repr(kv[0])))[0] for a, c in votes.items()}
        return cls(table, located=located)

    def of(self, action: str | None) -> Information:
        """What ``action`` carries; ``wait``, no action, and actions never seen carry nothing."""
        base = speech_id(action) if action is not None else WAIT
        if base == WAIT:
            return SILENT
        if self.located and action in self.table:
            return self.table[action]
        return self.table.get(base, Information("unknown"))
