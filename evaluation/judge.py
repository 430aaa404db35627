"""The automatic judge: is the agent's answer the one the customer's turn needed?

The thesis's judge marked an answer correct when it "provided the correct
information" or, for a turn that asked for nothing, was socially
appropriate.  The simulators write both sides of that into gold: a customer
turn's ``needs`` (a product and attribute for a question; acceptable acts,
perhaps of one product, otherwise) and an agent turn's ``carries`` (its act,
product, attribute).  A predicted agent *action* is a speech cluster, not one
utterance, so what it carries is the majority ``carries`` of the training
utterances in that cluster (:class:`ActionInformation`); memory phrases are
chapter 2's business and are not judged here.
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


SILENT = Information(YIELD)  # saying nothing (a yield, or no rule at all)


def carried(gold: dict | None) -> Information | None:
    """The information an agent turn's gold says it carries."""
    carries = (gold or {}).get("carries")
    if not carries:
        return None
    return Information(carries.get("act", ""), carries.get("product"), carries.get("attribute"))


def is_correct(needs: dict, answer: Information | None) -> bool:
    """Whether ``answer`` gives what a customer turn with gold ``needs`` asked for."""
    answer = answer or SILENT
    if needs.get("attribute"):
        return answer.product == needs.get("product") and answer.attribute == needs["attribute"]
    acts = needs.get("acts") or ()
    if answer.act not in acts:
        return False
    return not needs.get("product") or answer.product == needs["product"]


class ActionInformation:
    """Agent action id -> the majority information of its training utterances."""

    def __init__(self, table: dict[str, Information]):
        self.table = dict(table)

    @classmethod
    def from_members(cls, members) -> ActionInformation:
        """``members``: (agent action id, agent turn gold) for every clustered training utterance."""
        votes: dict[str, Counter] = {}
        for action, gold in members:
            info = carried(gold)
            if info is not None:
                votes.setdefault(action, Counter())[info] += 1
        return cls({a: max(c.items(), key=lambda kv: (kv[1], repr(kv[0])))[0] for a, c in votes.items()})

    def of(self, action: str | None) -> Information:
        """What ``action`` carries; ``wait``, no action, and actions never seen carry nothing."""
        base = speech_id(action) if action is not None else WAIT
        if base == WAIT:
            return SILENT
        return self.table.get(base, Information("unknown"))
