"""The `echoagent` command line. Each command is a thin shell over one library call;
library errors become a message and an exit code (2 for usage errors).

This is the only module that wires the parts together. Heavy imports (torch, the model)
happen inside the commands that need them, so `echoagent --help` stays fast.
"""

from __future__ import annotations

import sys
from typing import Annotated

import typer

import echoagent

app = typer.Typer(
    name="echoagent",
    help="Turn any voice agent into a live 3D avatar.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _fail(message: str, code: int = 2) -> typer.Exit:
    typer.secho(f"error: {message}", err=True, fg=typer.colors.RED)
    return typer.Exit(code)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"echoagent {echoagent.__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Show the version.")
    ] = False,
) -> None:
    """echoagent: a voice agent's audio in, time-aligned avatar motion out."""


# --- tools (echoagent.tools) ----------------------------------------------------------
# --- corpus (echoagent.corpus) --------------------------------------------------------
# --- eval (echoagent.eval) ------------------------------------------------------------
# --- train / bench (echoagent.generator) ----------------------------------------------
# --- serve (echoagent.server) ---------------------------------------------------------
# --- simulate (echoagent.sim) ---------------------------------------------------------


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        sys.exit(130)


if __name__ == "__main__":
    main()
