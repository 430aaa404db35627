import cuecard


def test_all_is_sorted_and_importable():
    names = list(cuecard.__all__)
    assert names == sorted(names)
    for name in names:
        assert hasattr(cuecard, name), name


def test_public_callables_are_documented():
    for name in cuecard.__all__:
        obj = getattr(cuecard, name)
        if callable(obj):
            assert obj.__doc__, f"{name} has no docstring"


def test_runtime_never_imports_the_compiler_or_torch():
    import subprocess
    import sys

    code = (
        "import sys, cuecard; from cuecard.runtime.interpreter import Interpreter; "
        "print(any(m.startswith('cuecard.compiler') or m == 'torch' for m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
