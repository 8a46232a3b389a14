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


def test_ci_minimum_constraints_pin_the_declared_lower_bounds():
    """.ci/run tests on .ci/constraints-min.txt: it must pin exactly the lower bound of
    every runtime dependency in pyproject.toml (torch: the one CPU build we install)."""
    import re
    import tomllib
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    deps = tomllib.loads((root / "pyproject.toml").read_text())["project"]["dependencies"]
    lower: dict[str, str] = {}
    for dep in deps:
        m = re.fullmatch(r"([A-Za-z0-9_.-]+)\s*>=\s*([0-9.]+)(,.*)?", dep.split(";")[0].strip())
        assert m, f"{dep!r} has no plain '>=' lower bound"
        lower[m.group(1).lower()] = m.group(2)
    pins: dict[str, str] = {}
    for line in (root / ".ci" / "constraints-min.txt").read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, _, ver = line.partition("==")
            pins[name.strip().lower()] = ver.strip()
    assert pins.keys() == lower.keys()

    def padded(v: str) -> tuple[int, ...]:
        parts = tuple(int(p) for p in v.split("."))
        return parts + (0,) * (3 - len(parts))

    for name, bound in lower.items():
        if name == "torch":
            assert padded(pins[name]) >= padded(bound)
        else:
            assert padded(pins[name]) == padded(bound), name
