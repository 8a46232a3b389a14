from __future__ import annotations

import echoagent.tools as tools


def test_all_is_sorted_complete_and_importable():
    names = tools.__all__
    assert list(names) == sorted(names, key=lambda n: (not n.isupper(), n))
    for name in names:
        assert hasattr(tools, name), name
    public = {n for n in dir(tools) if not n.startswith("_") and n != "annotations"}
    submodules = {"builtin", "context"}
    assert public - set(names) - submodules == set(), "exported but not in __all__"


def test_importing_the_tools_has_no_side_effects_and_no_torch():
    import subprocess
    import sys

    code = (
        "import sys, echoagent.tools, tools_schema;"
        "print('torch' in sys.modules, 'echoagent.cli' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
