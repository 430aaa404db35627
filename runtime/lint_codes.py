"""The lint codes, each documented as: what it finds, why it matters, an example.

Families: CC1 the file (loader errors), CC2 rules that conflict or cannot
fire, CC3 coverage of actions and topics, CC4 example utterances and names,
CC5 compiled evidence, CC6 plugins.  ``cuecard lint --explain CODE`` prints an entry.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class LintCode:
    code: str
    name: str
    severity: str
    what: str
    why: str
    example: str

    def explain(self) -> str:
        return (
            f"{self.code} {self.name} ({self.severity})\n\n"
            f"What it does\n    {self.what}\n\n"
            f"Why it matters\n    {self.why}\n\n"
            f"Example\n" + "\n".join("    " + line for line in self.example.strip("\n").splitlines())
        )


CODES: dict[str, LintCode] = {
    c.code: c
    for c in (
        LintCode(
            "CC101",
            "yaml-syntax",
            "error",
            "The file is not readable YAML: a syntax error, not UTF-8, over the size limit, or using anchors, "
            "aliases or custom tags.",
            "Nothing else can be checked until the file parses; aliases and tags are refused because rule sets are "
            "untrusted data.",
            "actions:\n  hello: {role: customer, says: hello\n# -> CC101 YAML syntax error: ... expected ',' or '}'",
        ),
        LintCode(
            "CC102",
            "schema",
            "error",
            "A field is missing, unknown, or has the wrong type or value for the rule-set schema "
            "(grammars/ruleset.schema.json).",
            "The interpreter would otherwise guess; editors using the same schema show the same problem while you "
            "type.",
            "hi_there: {role: agnt, says: Hi}\n# -> CC102 action 'hi_there' field 'role' must be one of customer, "
            "agent, not 'agnt'",
        ),
        LintCode(
            "CC103",
            "rule-syntax",
            "error",
            "A rule line does not follow grammars/rule.lark, or names the same kind of condition or effect twice.",
            "A rule that does not parse cannot run; the column points at the word that broke it.",
            "- IF customer hello THEN sy hi_there\n# -> CC103 rule syntax: THEN needs effects: 'say ACTION' or "
            "'topic TOPIC'",
        ),
        LintCode(
            "CC104",
            "undefined-reference",
            "error",
            "A rule, topic or alternative names an action, topic or location that is not defined, or an action of "
            "the wrong role.",
            "The rule could never fire or would say nothing; usually a typo, and the message suggests the closest "
            "name.",
            "- IF customer helo THEN say hi_there\n# -> CC104 undefined customer action 'helo'; did you mean 'hello'?",
        ),
        LintCode(
            "CC105",
            "duplicate-id",
            "error",
            "The same key appears twice in one mapping (two actions with one id), or an action is a trigger of two "
            "topics.",
            "YAML keeps only the last of two equal keys, silently dropping the first definition.",
            "actions:\n  hello: {role: customer, says: hello}\n  hello: {role: customer, says: hi}\n# -> CC105 "
            "duplicate key 'hello'",
        ),
        LintCode(
            "CC106",
            "format-version",
            "error",
            "The `cuecard:` format version is missing or not one this cuecard reads.",
            "A newer file may mean things this version does not know; it is refused rather than misread.",
            "cuecard: 7\n# -> CC106 unsupported format version 7; this cuecard reads version 1",
        ),
        LintCode(
            "CC201",
            "conflicting-rules",
            "error",
            "Two rules have the same conditions but different effects.",
            "Only the first can ever fire; the second is dead and the file says two things at once.",
            "- IF customer how_much_is_it, topic london THEN say london_price\n"
            "- IF customer how_much_is_it, topic london THEN say sahara_price   # CC201",
        ),
        LintCode(
            "CC202",
            "duplicate-rule",
            "warning",
            "Two rules have the same conditions and the same effects.",
            "The second adds nothing; editing one and not the other later creates a conflict.",
            "- IF customer hello THEN say hi_there\n- IF customer hello THEN say hi_there   # CC202",
        ),
        LintCode(
            "CC203",
            "shadowed-rule",
            "warning",
            "A rule can never fire: for every topic state, a more specific or earlier rule answers first.",
            "The rule is dead code; a reader expects it to matter.",
            "- IF customer how_much_is_it, topic none THEN say which_package\n"
            "- IF customer how_much_is_it, topic london THEN say london_price\n"
            "- IF customer how_much_is_it THEN say which_package   # CC203 (only topics: none, london)",
        ),
        LintCode(
            "CC204",
            "unreachable-topic",
            "warning",
            "A rule's condition names a topic nothing ever enters.",
            "No topic word, customer trigger, agent trigger or rule effect leads to that topic, so the rule cannot "
            "fire.",
            "topics: {london: {triggers: []}}\n- IF customer how_much_is_it, topic london THEN say london_price   "
            "# CC204",
        ),
        LintCode(
            "CC301",
            "customer-action-without-rule",
            "warning",
            "No rule names this customer action.",
            "When a customer does it, only a default rule (if any) answers: probably a forgotten rule.",
            "actions: {where_is_it: {role: customer, says: Where is it?}}   # no 'IF customer where_is_it ...'",
        ),
        LintCode(
            "CC302",
            "agent-action-never-said",
            "warning",
            "No rule says this agent action, not even as an alternative.",
            "The action is dead; or a rule meant to say it names something else.",
            "actions: {london_price: {role: agent, says: That is $1200.}}   # no 'say london_price'",
        ),
        LintCode(
            "CC303",
            "topic-never-entered",
            "warning",
            "A topic has no words, no customer trigger, no agent trigger that a rule says, and no rule sets it.",
            "The topic state can never be this topic, so rules conditioned on it are dead.",
            "topics: {london: {actions: [london_price]}}   # no triggers",
        ),
        LintCode(
            "CC304",
            "topic-never-left",
            "warning",
            "Once the conversation is in this topic, nothing moves it elsewhere.",
            "Every later ambiguous question is answered for this topic, however the conversation goes on.",
            "topics: {london: {triggers: [tell_me_about_london]}}   # the only topic with a trigger",
        ),
        LintCode(
            "CC401",
            "example-matches-other-action",
            "warning",
            "The matcher assigns an example utterance to a different action than the one listing it.",
            "The file contradicts itself: a customer saying exactly this example gets another action's reply.",
            "how_much_is_it: {examples: [tell me about london]}   # CC401 matches tell_me_about_london",
        ),
        LintCode(
            "CC402",
            "duplicate-example",
            "warning",
            "The same example utterance (ignoring case and punctuation) is listed under two actions.",
            "The matcher cannot tell the two actions apart on it; one of the listings is wrong.",
            "hello: {examples: [hi there]}\nhi: {examples: [Hi there!]}   # CC402",
        ),
        LintCode(
            "CC403",
            "name-not-said",
            "warning",
            "In a compiled rule set (one with a `compiled` section), fewer than half of an action's utterances (what "
            "it says and its examples) hold every content word of its name (little words such as 'the', 'is', 'it' "
            "and a '_2' suffix left out, words compared by stem; a name 'a_or_b' by either), while some word is said "
            "by half of them (where none is, the utterances share nothing a name could say: recognition noise).  A "
            "rule set written by hand names its acts as its author means them ('london_price') and is not checked.",
            "Rules are read by their actions' names: `IF customer how_much_is_it THEN say ten_days` misleads when "
            "the action's examples ask how long, where or who.  The compiler names an act after the words most of "
            "its utterances share; a hand edit that renames it, or changes its examples, is checked the same way.",
            "ten_days: {role: agent, says: [fourteen nights, that is fourteen nights]}\n"
            "# -> CC403 action 'ten_days': its name's words (ten, day) are said by 0% of its utterances",
        ),
        LintCode(
            "CC501",
            "low-support-rule",
            "warning",
            "A compiled rule rests on fewer observations than the minimum support (default 2).",
            "The thesis prunes pairs seen once: one observation is as likely noise as behaviour.",
            "- {rule: IF customer hello THEN say bye, support: 1, source: compiled}   # CC501",
        ),
        LintCode(
            "CC502",
            "probabilities",
            "warning",
            "A rule's probability and its alternatives' probabilities sum to more than 1, or an alternative is "
            "more likely than the rule's own action.",
            "The numbers beside a rule should describe it; inconsistent ones mislead a reader and the plugins' "
            "rescoring.",
            "- {rule: IF customer hello THEN say hi, probability: 0.3, alternatives: {bye: 0.6}}   # CC502",
        ),
        LintCode(
            "CC601",
            "plugin-missing",
            "error",
            "A plugin's file does not exist (paths are relative to the rule set).",
            "The runtime refuses to start without it.",
            "plugins: [{kind: memory-gru, path: travel.memory.pt}]   # no such file",
        ),
        LintCode(
            "CC602",
            "plugin-checksum",
            "error",
            "A plugin's file does not match the sha256 the rule set records.",
            "The weights are not the ones the rule set was built and tested with.",
            "plugins: [{kind: constant, path: p.bin, sha256: 00...}]   # file changed since",
        ),
        LintCode(
            "CC603",
            "plugin-unknown-kind",
            "error",
            "No scorer is registered under the plugin's kind.",
            "The runtime cannot load it; the message lists the known kinds.",
            "plugins: [{kind: memroy-gru, path: travel.memory.pt}]",
        ),
        LintCode(
            "CC604",
            "plugin-mismatch",
            "error",
            "The plugin's file does not fit the rule set: its actions no longer match the rule set's, its weights "
            "fail their own checksum, or the file is not a plugin of its kind.",
            "The runtime refuses to load it; retrain the plugin (`cuecard train memory`) after editing actions.",
            "plugins: [{kind: memory-gru, path: shop.memory.yaml, sha256: ...}]   # trained before an action was added",
        ),
    )
}


def severity(code: str) -> str:
    return CODES[code].severity if code in CODES else "error"
