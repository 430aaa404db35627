"""Topic words: P_trans (equation 4.5.3) for the customer's words instead of whole actions.

The thesis moves the topic state on customer *actions* whose next agent
action lies in one topic.  A speech cluster is a way of saying something
("tell me about ..."), and the thing it is about is often a single word that
the cluster does not separate: on the simulated travel agent the cluster
"tell me about london" holds "tell me about antarctica" and "tell me about the
sahara" as well, so it is no trigger, and the state stayed on the opening
while the customer asked for a package.  The same test on words finds the
package names ("sahara", "cruise", "london"): a content word whose turns the
agent answers with a move to one topic in at least ``theta5`` of them, seen
in at least ``min_count`` turns, becomes a word of that topic -- when the
share is ``theta5`` or more with the evidence for it: the lower Wilson bound
of the share (one standard error) must reach ``theta5``.  Recognition noise
is made of the corpus's own words, and a word heard five or six times in
noise can land in one topic four times by chance; measured on the simulated
travel agent (seed 0), such words ("could", "ticket", "plenty" for the
Sahara, "total" for London) were seen 5-6 times, the package names 30-190.

>>> turns = ([("tell me about the sahara", "desert_intro")] * 4 + [("tell me about london", "london_intro")] * 3
...          + [("how much is the sahara trip", "desert_price"), ("how much is the london trip", "london_price")] * 2)
>>> moves_to = {"desert_intro": "desert", "desert_price": "desert", "london_intro": "london", "london_price": "london"}
>>> topic_words(turns, moves_to, theta5=0.6, min_count=5)
{'desert': ('sahara',), 'london': ('london',)}
>>> topic_words(turns + [("what about london or the desert", "desert_intro")] * 2, moves_to, theta5=0.6, min_count=5)
{'desert': ('sahara',)}

(With two turns more, "london" is said in 7 turns, 5 of them London's: a share of 0.71 whose lower bound is 0.53.)

"tell", "about", "much" and "trip" are said in both topics' turns, none in 60% of them for one topic.
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict

from cuecard.runtime.text import content_stems, tokens, word_stems


def topic_words(
    customer_turns,
    moves_to: dict,
    *,
    theta5: float,
    min_count: int,
    theta5_action: float | None = None,
    aside: frozenset = frozenset(),
    odds: float = 0.0,
) -> dict[str, tuple[str, ...]]:
    """The words of each topic, most frequent first, written as the customer most often said them.

    ``customer_turns`` are (utterance, the agent action that answered it, or
    None), or (utterance, agent action, customer action); ``moves_to`` maps an
    agent action to the topic it moves the state to.  With the customer
    actions and ``theta5_action``: a word said mostly (``theta5``) in one
    customer action's turns tells no more than that action does, and is held
    to the action's threshold -- "huh" is the whole of "uh huh", and a
    backchannel one topic's "anything else?" happened to answer most often is
    no word of that topic; "london" is said in many actions' turns.

    Topics ``aside`` (the opening and the closing) get no words, and the
    turns answered by a move to them count neither for nor against another
    topic's word -- unless they are ``theta5`` or more of the word's turns:
    "goodbye", said before the closing's replies, is no word of the package
    a misheard goodbye was answered with a few times.  With the customer
    actions, a goodbye said in one action's turns is held to that action's
    threshold anyway, and the turns aside must be nearly all
    (``theta5_action``) of the word's: a customer who buys says the
    product's name before the closing's replies ("i'll take the nikon"), and
    at 5,000 simulated camera-shop interactions (seed 0) 62% of the turns
    saying "nikon" and 67% of those saying "sony" were such, and neither
    camera had a word; "thanks" was said before the closing in 99% of its.

    >>> moves_to = {"canon_answer": "canon", "ring_up": "closing", "nikon_answer": "nikon", "bye_back": "closing"}
    >>> turns = ([("does the canon come in red", "canon_answer")] * 5 + [("i'll take the canon", "ring_up")] * 5
    ...          + [("goodbye", "bye_back")] * 8 + [("goodbye", "nikon_answer")] * 5)
    >>> topic_words(turns, moves_to, theta5=0.6, min_count=5)
    {'canon': ('come', 'red'), 'closing': ('take',)}
    >>> topic_words(turns, moves_to, theta5=0.6, min_count=5, aside=frozenset({"closing"}))
    {'canon': ('canon', 'come', 'red')}

    (Without ``aside``, "canon" is said 5 times in 10 before the canon's answers; with it, the 8 goodbyes of 13
    answered by the closing keep "goodbye" from the Nikon, whose answer to 5 misheard goodbyes would make it a word.)

    >>> moves_to = {"nikon_answer": "nikon", "ring_up": "closing", "bye_back": "closing"}
    >>> buying = [("i'll take the nikon", "ring_up", "take_it"), ("i want to buy the nikon", "ring_up", "buy_it")]
    >>> thanks = [("thanks", "bye_back", "thanks"), ("ok thanks bye", "bye_back", "thanks_bye")]
    >>> turns = (buying * 4 + [("does the nikon come in black", "nikon_answer", "colour")] * 5 + thanks * 30
    ...          + [("thanks", "nikon_answer", "thanks"), ("ok thanks bye", "nikon_answer", "thanks_bye")] * 3)
    >>> topic_words(turns, moves_to, theta5=0.6, min_count=5, theta5_action=0.9, aside=frozenset({"closing"}))
    {'nikon': ('nikon',)}
    >>> topic_words([t[:2] for t in turns], moves_to, theta5=0.6, min_count=5, aside=frozenset({"closing"}))
    {'nikon': ('black', 'come')}

    (With the actions, "nikon" is said 8 times in 13 before the closing and 5 in 5 of the rest before the nikon's
    answers; "black" and "come" are said in one action's turns only, and held to its threshold.  "thanks", said 60
    times in 66 before the closing, is no word of the nikon either way.)

    ``odds``: a word is specific to its topic: the odds that its turns move
    there (at the share's lower bound) are at least ``odds`` times the odds
    for any turn that moves to a topic not aside.  Where one topic's
    triggers answer most of the turns that count, every everyday word
    passes the share test for it: on the simulated camera shop (the first
    1,500 of 2,000 interactions, seed 3) the topic clustering put the
    nikon's and the sony's introductions in the opening and the canon's in
    the canon's topic, 59% of the counted turns moved to the canon, and
    "one", "come", "how", "what", "about" became canon words (odds 1.2 to
    4 times the base); at run time they moved the state to the canon on
    every "is this one light?", the replays then said the other cameras'
    answers there, and one topic held all three cameras.  The cameras'
    names had 10 to 75 times the base odds (traced by a one-off
    instrumentation).  Measured end to end: docs/compiler.md.

    >>> moves_to = {"canon_answer": "canon", "nikon_answer": "nikon"}
    >>> turns = [("does the canon come in red", "canon_answer")] * 40
    >>> turns += [("does the nikon come in red", "nikon_answer")] * 8
    >>> topic_words(turns, moves_to, theta5=0.6, min_count=5)
    {'canon': ('canon', 'come', 'red'), 'nikon': ('nikon',)}
    >>> topic_words(turns, moves_to, theta5=0.6, min_count=5, odds=5)
    {'canon': ('canon',), 'nikon': ('nikon',)}

    (40 of the 48 turns move to the canon, odds 5; "come" and "red" are said in all 48, at the same odds.)
    """
    by_topic, written, within, base = word_counts(customer_turns, moves_to, aside)
    out: dict[str, list] = defaultdict(list)
    for stem, everywhere in by_topic.items():
        said = sum(everywhere.values())
        topics = Counter({t: n for t, n in everywhere.items() if t not in aside})
        if not topics:
            continue
        seen = sum(topics.values())
        if said - seen >= (theta5 if theta5_action is None else max(theta5, theta5_action)) * said:
            continue
        threshold = theta5
        topic, n = max(topics.items(), key=lambda kv: (kv[1], kv[0]))
        if theta5_action is not None and within[stem] and max(within[stem].values()) >= theta5 * said:
            threshold = max(theta5, theta5_action)
        lower = wilson_lower(n, seen)
        if seen >= min_count and lower >= threshold and _specific(lower, base.get(topic, 0.0), odds):
            out[topic].append((-n, stem))
    return {
        topic: tuple(written[stem].most_common(1)[0][0] for _, stem in sorted(found))
        for topic, found in sorted(out.items())
    }


def wilson_lower(successes: int, trials: int, z: float = 1.0) -> float:
    """The lower Wilson score bound of a share (``z`` standard errors): what ``successes / trials`` is at least.

    >>> round(wilson_lower(5, 5), 2), round(wilson_lower(4, 6), 2), round(wilson_lower(150, 194), 2)
    (0.83, 0.46, 0.74)
    """
    if trials == 0:
        return 0.0
    p, z2 = successes / trials, z * z
    centre = p + z2 / (2 * trials)
    spread = z * math.sqrt(p * (1 - p) / trials + z2 / (4 * trials * trials))
    return (centre - spread) / (1 + z2 / trials)


def _specific(lower: float, base: float, odds: float) -> bool:
    """Are the odds of ``lower`` at least ``odds`` times those of ``base`` (always, with one topic or no test)?"""
    if not odds or not 0.0 < base < 1.0:
        return True
    return lower / (1.0 - lower) >= odds * base / (1.0 - base)  # a Wilson lower bound is below 1


def word_counts(customer_turns, moves_to: dict, aside: frozenset = frozenset()):
    """Per content stem: how often its turns' replies moved the state to each topic; how it was written; in
    which customer actions' turns (when the turns name them) it was said; and per topic not ``aside``, its share
    of all the turns whose replies moved the state to one of those topics."""
    by_topic: dict[str, Counter] = defaultdict(Counter)
    written: dict[str, Counter] = defaultdict(Counter)
    within: dict[str, Counter] = defaultdict(Counter)
    # a corpus says the same things again and again: each distinct (text, topic, action) is analysed once and
    # counted as often as it was said, in order of first saying (so every count and key order is the same)
    said: Counter = Counter()
    for text, agent, *customer in customer_turns:
        topic = moves_to.get(agent)
        if topic is not None and text:
            said[(text, topic, tuple(customer))] += 1
    for (text, topic, customer), times in said.items():
        content = set(content_stems(text))
        for stem in content:
            by_topic[stem][topic] += times
            if customer:
                within[stem][customer[0]] += times
        for token, stem in zip(tokens(text), word_stems(text)):
            if stem in content:
                written[stem][token] += times
    moved = Counter()
    for (_, topic, _), times in said.items():
        if topic not in aside:
            moved[topic] += times
    total = sum(moved.values())
    base = {topic: n / total for topic, n in moved.items()} if total else {}
    return by_topic, written, within, base


def agent_topic_words(agent_turns, member_of: dict, *, min_count: int, specific: float) -> dict[str, str]:
    """Content stem -> topic, for the stems nearly all (``specific``) of whose utterances by the topics' members,
    and ``min_count`` of them, are one topic's members' (see :func:`named_by_their_words`).

    >>> turns = [("desert_price", "three thousand dollars"), ("london_price", "twelve hundred dollars")] * 3
    >>> agent_topic_words(turns, {"desert_price": "desert", "london_price": "london"}, min_count=3, specific=0.9)
    {'three': 'desert', 'thousand': 'desert', 'twelv': 'london', 'hundr': 'london'}
    """
    by_stem: dict[str, Counter] = defaultdict(Counter)
    for (action, text), times in Counter(agent_turns).items():  # each distinct turn analysed once
        if action in member_of and text:
            for stem in dict.fromkeys(content_stems(text)):
                by_stem[stem][member_of[action]] += times
    word_of = {}
    for stem, topics in by_stem.items():
        topic, n = max(topics.items(), key=lambda kv: (kv[1], kv[0]))
        if n >= min_count and n / sum(topics.values()) >= specific:
            word_of[stem] = topic
    return word_of


def named_by_their_words(
    agent_turns, member_of: dict, *, theta5: float, min_count: int, specific: float = 0.9
) -> dict[str, list[str]]:
    """Agent actions outside every topic whose own words name one topic, by topic.

    ``agent_turns`` are (agent action, what the agent said); ``member_of``
    maps the topics' member actions to their topic.  A content word is one
    topic's when nearly all (``specific``) of the members' utterances that say
    it, and ``min_count`` of them, are that topic's members': the agent's
    words are many, and a word of the answers' templates ("in total") is as
    often one topic's as another's.  An action outside
    every topic belongs to the topic whose words its utterances say, when at
    least ``theta5`` of the words they say are that topic's, in at least
    ``min_count`` of its utterances.  The agent names what it talks about: a
    product's introduction says the product's destination, as the product's
    answers do, though its P_trans is split (it is as often followed by the
    next product or the closing as by questions about it).

    >>> turns = [("desert_price", "it costs three thousand dollars"), ("desert_where", "the sahara in morocco")] * 3
    >>> turns += [("london_where", "central london in england")] * 3
    >>> turns += [("desert_intro", "sure the sahara takes you to morocco")] * 5
    >>> named_by_their_words(turns, {"desert_price": "desert", "desert_where": "desert", "london_where": "london"},
    ...                      theta5=0.6, min_count=3)
    {'desert': ['desert_intro']}
    """
    word_of = agent_topic_words(agent_turns, member_of, min_count=min_count, specific=specific)
    votes: dict[str, Counter] = defaultdict(Counter)
    voting: Counter = Counter()
    for (action, text), times in Counter(agent_turns).items():  # each distinct turn analysed once
        if action in member_of or not text:
            continue
        said = Counter(word_of[s] for s in set(content_stems(text)) if s in word_of)
        votes[action].update({topic: n * times for topic, n in said.items()})
        voting[action] += times if said else 0
    out: dict[str, list[str]] = defaultdict(list)
    for action, seen in votes.items():
        if not seen or voting[action] < min_count:
            continue
        topic, n = max(seen.items(), key=lambda kv: (kv[1], kv[0]))
        if n / sum(seen.values()) >= theta5:
            out[topic].append(action)
    return dict(out)
