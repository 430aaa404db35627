"""Stage 8: speech clusters the corpus uses interchangeably become one act with its phrasings; every act is named
by the words its utterances share.

The thesis's speech clustering finds phrasings ("bye have a nice day",
"thanks for stopping by"); a rule designer thinks in acts (the goodbye).  The
agent's clusters are merged first, by what they answer, the topics they are
said under and what follows them; then the customer's, by the acts that
answer them under every topic (:mod:`..interchangeable` holds the test).  An
act keeps its clusters' typical utterances as its phrasings (the agent says
them in turn; the matcher fits a centroid per customer phrasing), examples
drawn from every cluster, and the sum of their sizes.  Then every act is named
from the words most of its utterances share (:mod:`..action_names`), and the
draft's topics name acts instead of clusters.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import numpy as np
from scipy import sparse

from cuecard.runtime.model import Action, RuleSet, Topic
from cuecard.runtime.text import content_stems

from ..action_names import ActWords, act_names
from ..example_cleaning import clean_examples
from ..interchangeable import EARLIER, Occurrences, interchangeable
from ..speech_clustering import UNCLUSTERED
from ..state import AT, WAIT, CompileState, SpeechActions
from ..topic_word_clusters import USUAL, regrouped
from .sequences import sequences
from .topic_actions import topics_of_exchanges

AGAIN = 2  # a reply an act was given fewer times than this is no way it is answered
NONE = "-"  # the context where there is none: no previous agent act, no topic yet, the end of the interaction


def acts(state: CompileState) -> CompileState:
    params = state.params.acts
    if params.acts == "none":
        return state
    topic_of = topics_of_exchanges(state)
    agent = state.actions["agent"]
    if params.acts in ("both", "agent"):
        found = _agent_occurrences(state, topic_of)
        groups = _groups(found, len(agent.ids), state, earlier=params.act_earlier != "merge")
        unsaid: set[int] = set()
        if params.act_earlier == "fold":
            groups, unsaid = _folded(_groups(found, len(agent.ids), state, earlier=False), groups, agent.sizes)
        agent = _merged(agent, groups, state, unsaid)
    customer = state.actions["customer"]
    if params.acts in ("both", "customer"):
        replies = _replies(state, agent)
        customer = regrouped(state, replies, _customer_topics(state, topic_of))
        found = _customer_occurrences(state, topic_of, customer, agent)
        customer = _merged(customer, _groups(found, len(customer.ids), state), state)
        customer = _answered_as_usual(state, customer, replies)
    customer, agent = _named(state, customer, agent)
    renamed = {**_renames(state.actions["customer"], customer), **_renames(state.actions["agent"], agent)}
    after = sequences(replace(state, actions={"customer": customer, "agent": agent}))
    return replace(after, draft=_redrafted(state.draft, after, renamed), fitted=None)


def _groups(found: Occurrences, n: int, state: CompileState, *, earlier: bool = False) -> list[list[int]]:
    p = state.params.acts
    answers = p.act_answers if found.strata is None else p.act_replies
    least = {"answers": answers, "topics": p.act_topics, "places": p.act_topics}
    least = {name: bar for name, bar in least.items() if name in found.profiles}
    seed = state.params.speech.seed
    return interchangeable(
        found,
        n,
        least,
        alpha=p.act_alpha,
        permutations=p.act_permutations,
        seed=seed,
        earlier_alpha=p.act_earlier_alpha if earlier else 0.0,
    )


def _folded(coarse: list[list[int]], fine: list[list[int]], sizes) -> tuple[list[list[int]], set[int]]:
    """The groups found without the test on the customer's earlier words, and the clusters of each that the test
    keeps apart from the part holding its largest cluster: said only to a customer who said something of
    themselves, they are part of the act (what it answers, how often) but not phrasings a robot without memory says
    in turn.  The part with the largest cluster, not the largest part: a phrasing said to every customer is said
    more often than one said to some, while parts of a few clusters each can be within a turn of one size."""
    home = {k: i for i, group in enumerate(coarse) for k in group}
    parts: dict[int, list[list[int]]] = {}
    for group in fine:
        votes: dict[int, int] = {}
        for k in group:
            votes[home[k]] = votes.get(home[k], 0) + sizes[k]
        parts.setdefault(max(votes, key=lambda i: (votes[i], -i)), []).append(group)
    groups, unsaid = [], set()
    for pieces in parts.values():
        pieces = sorted(pieces, key=lambda g: (-max(sizes[k] for k in g), -sum(sizes[k] for k in g), g[0]))
        groups.append(sorted(k for g in pieces for k in g))
        unsaid.update(k for g in pieces[1:] for k in g)
    return sorted(groups), unsaid


# -- the contexts of each occurrence ---------------------------------------------------------------------------------


class _Contexts:
    """Binary contexts of occurrences, by family, as a sparse matrix."""

    def __init__(self):
        self.columns: dict[tuple[str, str], int] = {}
        self.rows: list[int] = []
        self.cols: list[int] = []
        self.n = 0

    def add(self, contexts) -> None:
        for context in set(contexts):
            self.rows.append(self.n)
            self.cols.append(self.columns.setdefault(context, len(self.columns)))
        self.n += 1

    def matrix(self) -> tuple[sparse.csr_matrix, tuple[str, ...]]:
        shape = (self.n, max(len(self.columns), 1))
        values = np.ones(len(self.rows))
        families = [""] * shape[1]
        for (family, _), j in self.columns.items():
            families[j] = family
        return sparse.csr_matrix((values, (self.rows, self.cols)), shape=shape), tuple(families)


class _SaidEarlier:
    """The content words the customer said in an interaction before a turn (the utterances come in the corpus's
    order, so one interaction's words are worked out once)."""

    def __init__(self, state: CompileState):
        self.turns = state.turns
        self.interaction = -1
        self.before: list[frozenset] = []

    def __call__(self, interaction: int, turn: int) -> frozenset:
        if interaction != self.interaction:
            self.interaction, self.before, so_far = interaction, [], set()
            for k, said in enumerate(self.turns[interaction].turns):
                self.before.append(frozenset(so_far))
                if k % 2 == 0:
                    so_far.update((EARLIER, stem) for stem in content_stems(said.text or ""))
        return self.before[max(0, min(turn, len(self.before) - 1))]


def _words(family: str, text: str | None) -> list[tuple[str, str]]:
    if text is None:
        return [(family, "(silence)")]
    return [(family, stem) for stem in content_stems(text)] or [(family, "(no words)")]


def _agent_occurrences(state: CompileState, topic_of: dict) -> Occurrences:
    """Per clustered agent utterance: the customer's words before and after it, its topic, the agent's previous
    cluster, the customer's earlier words; profiles: the customer utterance it answers (its vector), its topic."""
    labels = state.actions["agent"].labels
    agent_label = {(u.interaction, u.turn): int(k) for u, k in zip(state.utterances["agent"], labels)}
    customer_row = {(u.interaction, u.turn): i for i, u in enumerate(state.utterances["customer"])}
    customer_vectors = state.vectors["customer"].matrix
    contexts, answered, topics, places, kept = _Contexts(), [], [], [], []
    said_earlier = _SaidEarlier(state)
    for u, label in zip(state.utterances["agent"], labels):
        if label == UNCLUSTERED:
            continue
        turns = state.turns[u.interaction].turns
        before = turns[u.turn - 1].text if u.turn >= 1 else None
        after = turns[u.turn + 1].text if u.turn + 1 < len(turns) else NONE
        topic = topic_of.get((u.interaction, u.turn // 2))
        previous = agent_label.get((u.interaction, u.turn - 2), NONE)
        place = turns[u.turn].location or NONE
        contexts.add(
            [
                *_words("before", before),
                *_words("after", after),
                ("topic", str(topic)),
                ("at", place),
                ("previous", str(previous)),
                *said_earlier(u.interaction, u.turn - 1),
            ]
        )
        answered.append(customer_row.get((u.interaction, u.turn - 1), -1))
        topics.append(str(topic))
        places.append(place)
        kept.append(int(label))
    features, families = contexts.matrix()
    rows = np.array(answered, dtype=np.int64)
    answers = sparse.vstack([customer_vectors, sparse.csr_matrix((1, customer_vectors.shape[1]))]).tocsr()[rows]
    # where the agent stood says which product a phrasing is about ("it is light" at the nikon), as a topic does
    profiles = {"answers": answers, "topics": _one_hot(topics), "places": _one_hot(places)}
    return Occurrences(np.array(kept, dtype=np.int64), features, families, profiles)


def _replies(state: CompileState, agent: SpeechActions) -> dict[int, int]:
    """Customer utterance index -> the agent act that replied to it (where one did)."""
    act = {(u.interaction, u.turn): int(k) for u, k in zip(state.utterances["agent"], agent.labels) if k >= 0}
    out = {}
    for i, u in enumerate(state.utterances["customer"]):
        reply = act.get((u.interaction, u.turn + 1))
        if reply is not None:
            out[i] = reply
    return out


def _customer_topics(state: CompileState, topic_of: dict) -> dict[int, str | None]:
    """Customer utterance index -> the topic the reply to it was chosen under."""
    return {i: topic_of.get((u.interaction, u.turn // 2)) for i, u in enumerate(state.utterances["customer"])}


def _customer_occurrences(
    state: CompileState, topic_of: dict, customer: SpeechActions, agent: SpeechActions
) -> Occurrences:
    """Per clustered customer utterance: the agent act that replied and the agent's act before it, compared within
    the topic the reply was chosen under (the test's stratum); profiles: the reply, the topic.

    Answered alike *under every topic*: said under the same topics, and within each topic answered the same; that
    one is said a little more often under london than the other is no difference of its own.
    """
    act = {(u.interaction, u.turn): int(k) for u, k in zip(state.utterances["agent"], agent.labels)}
    contexts, replies, topics, places, kept = _Contexts(), [], [], [], []
    for u, label in zip(state.utterances["customer"], customer.labels):
        if label == UNCLUSTERED:
            continue
        turns = state.turns[u.interaction].turns
        reply = _reply(turns, u.turn + 1, act.get((u.interaction, u.turn + 1)))
        previous = act.get((u.interaction, u.turn - 1), NONE)
        contexts.add([("reply", reply), ("previous", str(previous))])
        replies.append(reply)
        topics.append(str(topic_of.get((u.interaction, u.turn // 2))))
        places.append(turns[u.turn].location or NONE)
        kept.append(int(label))
    features, families = contexts.matrix()
    # within a topic and where the customer stood: at the nikon "is it light" is answered about the nikon
    stratum = {key: i for i, key in enumerate(dict.fromkeys(zip(topics, places)))}
    strata = np.array([stratum[key] for key in zip(topics, places)], dtype=np.int64)
    profiles = {"answers": _one_hot(replies), "topics": _one_hot(topics)}
    return Occurrences(np.array(kept, dtype=np.int64), features, families, profiles, strata)


def _reply(turns, index: int, act: int | None) -> str:
    if index >= len(turns):
        return NONE
    if turns[index].is_yield:
        return WAIT
    return str(act) if act is not None and act != UNCLUSTERED else "(unclustered)"


def _one_hot(values: list[str]) -> sparse.csr_matrix:
    column = {v: j for j, v in enumerate(dict.fromkeys(values))}
    rows = np.arange(len(values))
    cols = np.array([column[v] for v in values], dtype=np.int64)
    return sparse.csr_matrix((np.ones(len(values)), (rows, cols)), shape=(len(values), max(len(column), 1)))


# -- acts from groups of clusters --------------------------------------------------------------------------------------


def _merged(found: SpeechActions, groups: list[list[int]], state: CompileState, unsaid=frozenset()) -> SpeechActions:
    """One act per group, the largest first: its clusters' labels, phrasings, examples and sizes together (the
    ``unsaid`` clusters' utterances count for the act; their typical utterances are no phrasings of it)."""
    sizes = np.asarray(found.sizes)
    groups = sorted(groups, key=lambda g: (-int(sizes[g].sum()), g[0]))
    relabel = np.full(len(found.ids) + 1, UNCLUSTERED, dtype=np.int64)
    says, also, examples, totals = [], [], [], []
    share = state.params.acts.act_phrasing_share
    for index, group in enumerate(groups):
        members = sorted(group, key=lambda k: (-found.sizes[k], k))
        relabel[members] = index
        total = int(sizes[members].sum())
        said = [k for k in members if k not in unsaid] or members[:1]
        shown = [k for k in said if k == said[0] or found.sizes[k] >= share * total]
        phrasings = list(dict.fromkeys(found.says[k] for k in shown))
        says.append(phrasings[0])
        also.append(tuple(phrasings[1:]))
        shown_sizes = [found.sizes[k] for k in shown]
        examples.append(
            _covering([found.examples[k] for k in shown], shown_sizes, state.params.max_examples, phrasings)
        )
        totals.append(total)
    labels = np.where(found.labels >= 0, relabel[np.maximum(found.labels, 0)], UNCLUSTERED)
    ids = tuple(f"act{i}" for i in range(len(groups)))  # named once both roles are merged (_named)
    return SpeechActions(labels, ids, tuple(says), tuple(examples), tuple(totals), found.share_clustered, tuple(also))


def _covering(member_examples: list[tuple[str, ...]], sizes: list[int], k: int, phrasings) -> tuple[str, ...]:
    """Up to ``k`` examples from the act's clusters, each its share of them by its size (one at least), each
    cluster's most typical first; the phrasings stand for themselves and are not repeated."""
    said = set(phrasings)
    pools = [[e for e in examples if e not in said] for examples in member_examples]
    total = sum(sizes) or 1
    quota = [max(1, round(k * n / total)) for n in sizes]
    out: dict[str, None] = {}
    for position in range(max((len(p) for p in pools), default=0)):
        for pool, most in zip(pools, quota):
            if position < min(len(pool), most) and len(out) < k:
                out.setdefault(pool[position])
    return tuple(out)


def _answered_as_usual(state: CompileState, found: SpeechActions, replies: dict) -> SpeechActions:
    """The customer's acts without the phrasings and examples the agent answered as the act seldom is: every turn
    saying one got a reply under :data:`USUAL` of the act's, or one given to the act once (no way it is answered).
    "let's book the city break in london", clustered with "tell me about the city break in london" for the name
    they share, is answered "great choice"; shown as a phrasing or an example of the "tell me about" it would tell
    a reader, and the matcher, what that act is not.  An act keeps its typical utterance whatever it says, where no
    phrasing of it is answered as usual."""
    texts = [u.text for u in state.utterances["customer"]]
    counts: list[Counter] = [Counter() for _ in found.ids]
    by_text: list[dict] = [{} for _ in found.ids]
    for i, label in enumerate(found.labels):
        reply = replies.get(i)
        if label >= 0 and reply is not None:
            counts[label][reply] += 1
            by_text[label].setdefault(texts[i], set()).add(reply)
    also = found.also_says or ((),) * len(found.ids)
    says, more, examples = [], [], []
    for k in range(len(found.ids)):
        total = sum(counts[k].values()) or 1
        usual = {reply for reply, n in counts[k].items() if n >= max(USUAL * total, AGAIN)}
        denied = {text for text, got in by_text[k].items() if not got & usual}
        phrasings = [p for p in (found.says[k], *also[k]) if p not in denied] or [found.says[k]]
        says.append(phrasings[0])
        more.append(tuple(phrasings[1:]))
        examples.append(tuple(e for e in found.examples[k] if e not in denied))  # _covering left out the phrasings
    return replace(found, says=tuple(says), also_says=tuple(more), examples=tuple(examples))


def _named(state: CompileState, customer: SpeechActions, agent: SpeechActions):
    """Both roles' acts named from the words their utterances in the file (phrasings and examples) share: what a
    reader, and lint's CC403, judges the name by.  Unique across roles and ``wait``.  The examples are first
    cleaned as the file's will be (:mod:`..example_cleaning`: no repeats, no customer's the matcher gives another
    act), so the name is judged on what the file shows."""
    taken = {WAIT}
    out = []
    customer, agent = _cleaned(customer, agent, state.draft.matcher)
    for found in (customer, agent):
        words = []
        for index, says in enumerate(found.says):
            phrasings = (says, *(found.also_says[index] if found.also_says else ()))
            words.append(ActWords.of(phrasings, dict.fromkeys((*phrasings, *found.examples[index]))))
        out.append(replace(found, ids=tuple(act_names(words, taken))))
    return out[0], out[1]


def _cleaned(customer: SpeechActions, agent: SpeechActions, settings) -> tuple[SpeechActions, SpeechActions]:
    acts = []
    for role, found in (("customer", customer), ("agent", agent)):
        also = found.also_says or ((),) * len(found.ids)
        acts.extend(
            Action(f"{role}{k}", role, says, examples, also_says=more)
            for k, (says, examples, more) in enumerate(zip(found.says, found.examples, also))
        )
    cleaned = clean_examples(acts, settings)
    n = len(customer.ids)
    return (
        replace(customer, examples=tuple(a.examples for a in cleaned[:n])),
        replace(agent, examples=tuple(a.examples for a in cleaned[n:])),
    )


def _renames(before: SpeechActions, after: SpeechActions) -> dict[str, str]:
    """Old speech action id -> the id of the act it is part of."""
    out = {}
    for u_before, u_after in zip(before.labels, after.labels):
        if u_before != UNCLUSTERED:
            out.setdefault(before.ids[u_before], after.ids[u_after])
    return out


def _redrafted(draft: RuleSet, after: CompileState, renamed: dict[str, str]) -> RuleSet:
    """The draft over acts: its topics name acts.  An act whose clusters were members (or triggers) of two topics is
    the member (trigger) of the one whose clusters hold more of its utterances."""
    size = {a.id: a.size or 0 for a in draft.actions}
    known = set(after.catalogue)

    def act_of(action_id: str) -> str:
        speech, _, location = action_id.partition(AT)
        new = renamed.get(speech, speech)
        return f"{new}{AT}{location}" if location else new

    def homes(field: str) -> dict[str, str]:
        weight: dict = {}
        for t in draft.topics:
            for a in getattr(t, field):
                key = act_of(a)
                weight.setdefault(key, {}).setdefault(t.id, 0)
                weight[key][t.id] += size.get(a, 0) + 1
        return {a: max(w, key=lambda t: (w[t], -list(w).index(t))) for a, w in weight.items()}

    member_of, trigger_of = homes("actions"), homes("triggers")
    topics = []
    for t in draft.topics:
        members = tuple(dict.fromkeys(a for a in map(act_of, t.actions) if a in known and member_of[a] == t.id))
        triggers = tuple(dict.fromkeys(a for a in map(act_of, t.triggers) if a in known and trigger_of[a] == t.id))
        topics.append(Topic(t.id, members, triggers, t.description, t.words))
    return replace(draft, actions=tuple(after.catalogue.values()), topics=tuple(topics))
