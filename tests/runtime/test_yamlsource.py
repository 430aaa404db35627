import glob

import pytest
import yaml
from helpers import ROOT, fixture

from cuecard.runtime import yamlsource

FILES = sorted(glob.glob(fixture("*", "*.yaml")) + glob.glob(f"{ROOT}/rules/*.yaml"))


def _marks(node, out):
    out.append(
        (
            type(node).__name__,
            node.tag,
            node.value if isinstance(node, yaml.ScalarNode) else None,
            node.start_mark.index,
            node.start_mark.line,
            node.start_mark.column,
            node.end_mark.index,
            getattr(node, "style", None) or None,
        )
    )
    if isinstance(node, yaml.SequenceNode):
        for item in node.value:
            _marks(item, out)
    elif isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            _marks(k, out)
            _marks(v, out)
    return out


@pytest.mark.skipif(not yaml.__with_libyaml__, reason="PyYAML without libyaml: only the Python composer exists")
@pytest.mark.parametrize("path", FILES)
def test_libyaml_and_python_composers_agree(path):
    """Positions must not depend on whether PyYAML was built with libyaml."""
    text = open(path, encoding="utf-8").read()
    try:
        python_tree = yaml.compose(text, Loader=yamlsource._SafeComposer)
    except yaml.YAMLError as exc:
        with pytest.raises(yaml.YAMLError) as info:
            yamlsource.compose(text)
        assert (info.value.problem_mark.line, info.value.problem_mark.column) == (
            exc.problem_mark.line,
            exc.problem_mark.column,
        )
        return
    fast_tree = yamlsource.compose(text)
    assert (_marks(fast_tree, []) if fast_tree else None) == (_marks(python_tree, []) if python_tree else None)


def test_non_ascii_positions_count_characters():
    doc = yamlsource.read_yaml("x.yaml", "name: café\nrules: [ü, 3]\n")
    assert doc.span(("rules", 1)).column == 12
