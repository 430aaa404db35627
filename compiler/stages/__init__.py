"""The compile stages, one module each, run in this order by :mod:`cuecard.compiler.pipeline`.

Each module defines the function it is named after: it takes the
:class:`~cuecard.compiler.state.CompileState` and returns a new one with its
own field filled in.

    turns           turn taking normalised; the utterances of each role
    vectors         stem n-grams + keywords, per role (the runtime's vectorizer)
    speech_actions  speech clustering per role, typical utterances, readable ids
    sequences       each interaction as exchanges of actions, agent location folded in
    topics          support over windows of actions, topic clustering (theta1..theta4)
    triggers        P_trans: which actions and customer words move the topic state
    topic_actions   an agent speech cluster said under two topics, each in its own words, split in two
    acts            clusters used interchangeably merged into acts with their phrasings; acts named
    rules           the corpus replayed: argmax P(agent | customer, topic), pruned, trimmed, by topic
"""
