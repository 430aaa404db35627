"""Render a turn's :class:`~cuecard.runtime.interpreter.Trace` for people and for machines."""

from __future__ import annotations

from .interpreter import Interpreter, Trace


def _rule_ref(rule) -> str:
    where = f"line {rule.span.line}" if rule.span else "rule"
    return f"{where}: {rule.line}"


def explain(interpreter: Interpreter, trace: Trace) -> str:
    """A multi-line answer to 'why did the agent do that?'."""
    said = "(silence)" if trace.utterance is None else repr(trace.utterance)
    lines = [f"turn {trace.turn}: customer {said}" + (f" at {trace.location}" if trace.location else "")]
    if trace.utterance is not None:
        if trace.customer_action is not None:
            lines.append(f"  matched     {trace.customer_action} (similarity {trace.similarity:.2f})")
        else:
            threshold = interpreter.ruleset.matcher.threshold
            lines.append(
                f"  matched     nothing: best similarity {trace.similarity or 0:.2f} is below the threshold "
                f"{threshold:.2f}"
            )
        if trace.runner_ups:
            lines.append("  runner-ups  " + ", ".join(f"{a} {s:.2f}" for a, s in trace.runner_ups))
    moved = "; ".join(trace.topic_moves) if trace.topic_moves else "no update"
    lines.append(f"  topic       {trace.topic_before or 'none'} -> {trace.topic_after or 'none'} ({moved})")
    if trace.topic_probabilities:
        lines.append("  estimator   " + ", ".join(f"{c} {p:.2f}" for c, p in trace.topic_probabilities[:4]))
    if trace.topic_rule is not None:
        lines.append(f"  topic rule  {_rule_ref(trace.topic_rule)}")
    if trace.rule is None:
        lines.append("  rule        none matched: the agent does not reply")
    else:
        lines.append(f"  rule        {_rule_ref(trace.rule)}")
        if trace.rule.support is not None or trace.rule.evidence:
            bits = []
            if trace.rule.support is not None:
                bits.append(f"support {trace.rule.support}")
            if trace.rule.evidence:
                bits.append("e.g. " + ", ".join(trace.rule.evidence[:3]))
            lines.append("  evidence    " + "; ".join(bits))
        for c, notes in zip(trace.candidates, interpreter.candidate_notes(trace)):
            plugin = "".join(f", {k} {v:.2f}" for k, v in c.plugin_scores)
            lines.append(f"  candidate   {c.action} p={c.probability:.2f}{plugin} -> score {c.score:.2f}")
            lines.extend(f"              {note}" for note in notes)
    if trace.action is not None:
        turn = f" (phrasing {trace.phrasing + 1} of {trace.phrasings}, in turn)" if trace.phrasings > 1 else ""
        lines.append(f"  said        {trace.action}: {trace.says!r}{turn}")
    for kind, notes in trace.plugin_notes:
        for n, note in enumerate(notes):
            lines.append(f"  {kind if n == 0 else '':<11} {note}" if len(kind) <= 11 else f"  {kind}: {note}")
    misses = interpreter.near_misses(trace)
    if misses:
        lines.append("  near misses")
        for miss in misses:
            if miss.differs_on == "topic":
                why = f"had the topic been {miss.needed or 'none'}"
            else:
                why = f"had the utterance matched {miss.needed} (similarity {miss.similarity:.2f})"
            lines.append(f"    {_rule_ref(miss.rule)}   [{why}]")
    return "\n".join(lines)


def trace_dict(interpreter: Interpreter, trace: Trace) -> dict:
    """The whole trace as JSON-ready data."""

    def rule(r, index):
        if r is None:
            return None
        return {
            "index": index,
            "line": r.line,
            "source_line": r.span.line if r.span else None,
            "source": r.source,
            "support": r.support,
            "probability": r.probability,
        }

    return {
        "turn": trace.turn,
        "utterance": trace.utterance,
        "silence": trace.utterance is None,
        "location": trace.location,
        "customer_action": trace.customer_action,
        "understood": trace.understood,
        "similarity": trace.similarity,
        "runner_ups": [{"action": a, "similarity": s} for a, s in trace.runner_ups],
        "topic_before": trace.topic_before,
        "topic_after": trace.topic_after,
        "topic_for_reply": trace.topic_for_reply,
        "topic_moves": list(trace.topic_moves),
        "topic_probabilities": dict(trace.topic_probabilities),
        "topic_rule": rule(trace.topic_rule, trace.topic_rule_index),
        "rule": rule(trace.rule, trace.rule_index),
        "candidates": [
            {
                "action": c.action,
                "probability": c.probability,
                "plugin_scores": dict(c.plugin_scores),
                "score": c.score,
                "notes": list(notes),
            }
            for c, notes in zip(trace.candidates, interpreter.candidate_notes(trace))
        ],
        "action": trace.action,
        "says": trace.says,
        "phrasing": trace.phrasing,
        "phrasings": trace.phrasings,
        "plugins": {kind: list(notes) for kind, notes in trace.plugin_notes},
        "near_misses": [
            {
                "rule": m.rule.line,
                "source_line": m.rule.span.line if m.rule.span else None,
                "differs_on": m.differs_on,
                "needed": m.needed,
                "similarity": m.similarity,
            }
            for m in interpreter.near_misses(trace)
        ],
    }
