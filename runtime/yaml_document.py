"""A YAML file read into plain data, with where every value and key was written: what both readers give.

:mod:`.yamlsource` builds it from the parser's events, :mod:`.canonical_yaml`
from the lines of a file in the writer's own layout; the loader, the schema
and the linter read it the same way whichever made it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .errors import Span

MAX_BYTES = 16 * 1024 * 1024
MAX_DEPTH = 64

Path = tuple  # a JSON-pointer-like path of keys and indices


@dataclass
class YamlDocument:
    """Plain data of a YAML file plus the node behind every value and key.

    A node is the parser's event that began it, or what the layout reader made
    in its place (its marks and scalar style), kept rather than a span: a span
    is made only when someone asks for one, which is rare (an error) next to
    the number of nodes in a file.
    """

    path: str
    text: str
    data: object = None
    nodes: dict = field(default_factory=dict)
    key_nodes: dict = field(default_factory=dict)
    # a sequence's path -> the nodes of its scalar items, by index (None where the item is a collection, in nodes):
    # most of a rule set's nodes are example utterances, and a path made for each was a fifth of reading one
    items: dict = field(default_factory=dict)
    diagnostics: list = field(default_factory=list)
    fatal: bool = False  # the text could not be parsed at all

    def span(self, path: Path, *, key: bool = False) -> Span:
        """The span of the node at ``path``, or of its nearest existing parent."""
        probe = tuple(path)
        while probe:
            node = (self.key_nodes.get(probe) if key else None) or self.node(probe)
            if node is not None:
                return mark_span(self.path, node.start_mark)
            probe = probe[:-1]
        root = self.nodes.get(())
        return mark_span(self.path, root.start_mark) if root is not None else Span(self.path, 1, 1)

    def scalar(self, path: Path) -> tuple[str | None, int, int]:
        """(style, start index, end index) of the scalar at ``path`` in ``text``."""
        node = self.node(path)
        if node is None:
            raise KeyError(path)
        return node.style or None, node.start_mark.index, node.end_mark.index  # libyaml says "" for plain

    def node(self, path: Path):
        """The parser's event that began the value at ``path``, or None."""
        node = self.nodes.get(path)
        if node is None and path and type(path[-1]) is int:
            items = self.items.get(path[:-1])
            if items is not None and 0 <= path[-1] < len(items):
                node = items[path[-1]]
        return node


def mark_span(path: str, mark) -> Span:
    """The 1-based span of a parser's (0-based) mark in ``path``."""
    return Span(path, mark.line + 1, mark.column + 1)


# implicit tags whose resolver patterns (PyYAML's) never match a value with a space in it; timestamps may have one
_SPACELESS_TAGS = frozenset(
    "tag:yaml.org,2002:" + name for name in ("bool", "null", "int", "float", "merge", "value", "yaml")
)


def spaceless_firsts(implicit: dict) -> frozenset:
    """The first characters of ``implicit`` (a resolver's first character -> (tag, pattern) pairs) all of whose
    patterns refuse a value with a space: a plain scalar beginning with one of them and holding a space is a string.
    """
    return frozenset(first for first, pairs in implicit.items() if all(tag in _SPACELESS_TAGS for tag, _ in pairs))
