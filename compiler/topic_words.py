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
in at least ``min_count`` turns, becomes a word of that topic.

>>> turns = ([("tell me about the sahara", "desert_intro")] * 4 + [("tell me about london", "london_intro")] * 3
...          + [("how much is the sahara trip", "desert_price"), ("how much is the london trip", "london_price")] * 2)
>>> moves_to = {"desert_intro": "desert", "desert_price": "desert", "london_intro": "london", "london_price": "london"}
>>> topic_words(turns, moves_to, theta5=0.6, min_count=5)
{'desert': ('sahara',), 'london': ('london',)}

"tell", "about", "much" and "trip" are said in both topics' turns, none in 60% of them for one topic.
"""

from __future__ import annotations

from collections import Counter, defaultdict

from cuecard.runtime.text import content_stems, tokens, word_stems


def topic_words(customer_turns, moves_to: dict, *, theta5: float, min_count: int) -> dict[str, tuple[str, ...]]:
    """The words of each topic, most frequent first, written as the customer most often said them.

    ``customer_turns`` are (utterance, the agent action that answered it, or
    None); ``moves_to`` maps an agent action to the topic it moves the state to.
    """
    by_topic: dict[str, Counter] = defaultdict(Counter)
    written: dict[str, Counter] = defaultdict(Counter)
    for text, agent in customer_turns:
        topic = moves_to.get(agent)
        if topic is None or not text:
            continue
        content = set(content_stems(text))
        for stem in content:
            by_topic[stem][topic] += 1
        for token, stem in zip(tokens(text), word_stems(text)):
            if stem in content:
                written[stem][token] += 1
    out: dict[str, list] = defaultdict(list)
    for stem, topics in by_topic.items():
        seen = sum(topics.values())
        topic, n = max(topics.items(), key=lambda kv: (kv[1], kv[0]))
        if seen >= min_count and n / seen >= theta5:
            out[topic].append((-n, stem))
    return {
        topic: tuple(written[stem].most_common(1)[0][0] for _, stem in sorted(found))
        for topic, found in sorted(out.items())
    }
