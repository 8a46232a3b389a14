import subprocess
import sys

import echoagent


def test_public_api_is_sorted_and_importable():
    names = echoagent.__all__
    assert list(names) == sorted(names, key=lambda n: (not n.isupper(), n.startswith("_"), n))
    for name in names:
        assert hasattr(echoagent, name), name


def test_import_does_not_pull_torch():
    code = (
        "import sys, echoagent, echoagent.cli, echoagent.events, echoagent.generator;"
        "print('torch' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_cli_version():
    out = subprocess.run(
        [sys.executable, "-m", "echoagent.cli", "--version"], capture_output=True, text=True
    )
    assert out.returncode == 0
    assert out.stdout.strip() == f"echoagent {echoagent.__version__}"


def test_the_command_line_starts_without_the_numeric_stack():
    # `echoagent --help` must load nothing heavy: each public name loads on first use.
    code = (
        "import sys, echoagent, echoagent.cli;"
        "print(sorted(m for m in ('numpy', 'torch', 'websockets', 'jsonschema') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
    assert echoagent.Avatar.__module__ == "echoagent.embed"  # a lazy name resolves
