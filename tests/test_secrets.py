"""Secrets stay out of logs and recordings (docs/security.md): a full run with every kind
of secret the project handles, then a grep of everything it wrote.

The run: ``echoagent serve --token`` in a subprocess (its stdout and stderr are the
server's logs), a simulated conversation against a real service's fake (ElevenLabs
with an API key and a private agent's signed URL, or OpenAI with an API key) whose motion comes from that server over the token,
with every logger of this process at DEBUG, a live viewer on, and two failed attempts
(a wrong server token, a wrong API key) whose errors are logged too. Then every
secret is looked for, as text, in every log line and every byte of every file in the
recording directory.
"""

from __future__ import annotations

import logging
import os
import re
import subprocess
import sys
from functools import partial
from pathlib import Path
from typing import Any

import anyio
import pytest

from adapters.environment import agent_from_environment
from echoagent.errors import EchoAgentError
from echoagent.generator.remote import RemoteGenerator
from echoagent.sim import ScriptLine, SimulationOptions, run_simulation

SERVER_TOKEN = "tok-3f9c1e7a55d2-SECRET"
ELEVENLABS_KEY = "xi-8b1d0c66a4e9-SECRET"
OPENAI_KEY = "sk-proj-7c2e94d1b0aa-SECRET"
WRONG_TOKEN = "tok-wrong-0d5e-SECRET"  # (names, not literals, in the calls: a logged
WRONG_KEYS = {"elevenlabs": "xi-wrong-91ac-SECRET", "openai": "sk-wrong-44f0-SECRET"}  # traceback
# quotes the calling source line, and a literal there would be found in the log)


class _Capture(logging.Handler):
    """Every log record of this process, formatted as a log file would have it."""

    def __init__(self) -> None:
        super().__init__(logging.DEBUG)
        self.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s %(message)s"))
        self.lines: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.lines.append(self.format(record))  # exc_info included: tracebacks too


def _start_server(tmp_path: Path) -> tuple[subprocess.Popen[str], str, Path]:
    log_path = tmp_path / "serve.log"
    log_file = log_path.open("w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "echoagent.cli", "serve", "--port", "0", "--generator", "fake",
         "--token", SERVER_TOKEN],
        stdout=subprocess.PIPE, stderr=log_file, text=True)
    assert proc.stdout is not None
    for line in proc.stdout:
        log_file.write(line)
        m = re.search(r"(ws://\S+)", line)
        if m:
            log_file.flush()
            return proc, m.group(1), log_path
    proc.kill()
    raise AssertionError(f"echoagent serve did not start: {log_path.read_text()}")


def _stop_server(proc: subprocess.Popen[str], log_path: Path) -> str:
    proc.terminate()
    rest, _ = proc.communicate(timeout=30)
    with log_path.open("a") as f:
        f.write(rest)
    return log_path.read_text()


@pytest.mark.slow
@pytest.mark.parametrize("provider", ["elevenlabs", "openai"])
def test_no_key_token_or_signed_url_in_logs_or_recordings(tmp_path, monkeypatch, provider):
    from adapters.testing import (
        FakeElevenLabsServer,
        FakeOpenAIRealtimeServer,
        Script,
        Turn,
        synth_speech,
    )

    def brain(text: str) -> Turn:
        return Turn(synth_speech(0.8, seed=len(text)), f"You said: {text}", [])

    capture = _Capture()
    root = logging.getLogger()
    old_level = root.level
    root.addHandler(capture)
    root.setLevel(logging.DEBUG)
    proc, url, log_path = _start_server(tmp_path)
    secrets: list[str] = [SERVER_TOKEN]
    out = tmp_path / "rec"
    errors: list[str] = []

    async def go() -> Any:
        fake: Any
        if provider == "elevenlabs":
            fake = FakeElevenLabsServer(Script(brain=brain), api_key=ELEVENLABS_KEY,
                                        require_signed_url=True)
        else:
            fake = FakeOpenAIRealtimeServer(Script(brain=brain), api_key=OPENAI_KEY)
        async with fake:
            if provider == "elevenlabs":
                monkeypatch.setenv("ELEVENLABS_AGENT_ID", fake.agent_id)
                monkeypatch.setenv("ELEVENLABS_BASE_URL", fake.base_url)
                monkeypatch.setenv("ELEVENLABS_API_KEY", ELEVENLABS_KEY)
                original = fake._http

                async def record_signed_urls(req: Any) -> Any:  # the signature is a secret too
                    resp = await original(req)
                    signed = getattr(resp, "body", {}) or {}
                    if isinstance(signed, dict) and "signed_url" in signed:
                        secrets.append(signed["signed_url"].split("conversation_signature=")[1])
                    return resp

                fake._http = record_signed_urls
            else:
                monkeypatch.setenv("OPENAI_API_KEY", OPENAI_KEY)
                monkeypatch.setenv("OPENAI_BASE_URL", fake.base_url + "/v1")
            monkeypatch.setenv("ECHOAGENT_TOKEN", SERVER_TOKEN)
            # two failures first: their messages must not echo what was sent
            try:
                await RemoteGenerator(url, token=WRONG_TOKEN, reconnect_attempts=0).connect()
            except EchoAgentError as err:
                errors.append(str(err))
                logging.getLogger("test").warning("failed as expected: %s", err, exc_info=True)
            secrets.append(WRONG_TOKEN)
            wrong = WRONG_KEYS[provider]
            env_name = "ELEVENLABS_API_KEY" if provider == "elevenlabs" else "OPENAI_API_KEY"
            with monkeypatch.context() as m:
                m.setenv(env_name, wrong)
                try:
                    agent = agent_from_environment(provider, _registry())
                    await agent.connect()
                    await agent.aclose()
                except EchoAgentError as err:
                    errors.append(str(err))
                    logging.getLogger("test").warning("failed as expected: %s", err, exc_info=True)
            assert all("token" in v or "key" in v for v in fake.violations), fake.violations
            fake.violations.clear()  # the wrong key, refused as it should be
            secrets.append(wrong)
            result = await run_simulation(SimulationOptions(
                script=[ScriptLine("hello there", after=0.2), ScriptLine("tell me more", after=0.3)],
                agent=provider, generator=url, out=out, live=True, live_port=0,
                tail_seconds=0.5, reply_timeout=5.0),
                agent_factory=partial(agent_from_environment, provider))
            return result

    try:
        result = anyio.run(go)
    finally:
        root.removeHandler(capture)
        root.setLevel(old_level)
        server_log = _stop_server(proc, log_path)
    assert len(errors) == 2, errors  # both failures happened (and were logged)
    assert result.steps > 0 and (out / "motion.bvh").exists()  # the run went through
    assert "refused a handshake" in server_log  # the wrong token, logged by the server
    if provider == "elevenlabs":
        assert len(secrets) >= 4  # a signed URL was minted and used
    logs = "\n".join([*capture.lines, server_log, *errors])
    files = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert {"timeline.jsonl", "replay.html", "packets.journal", "audio.wav"} <= {p.name for p in files}
    for secret in secrets:
        assert secret not in logs, f"{secret!r} is in the logs"
        for path, data in files.items():
            assert secret.encode() not in data, f"{secret!r} is in {path.name}"
    assert os.environ.get("ECHOAGENT_TOKEN") == SERVER_TOKEN  # (monkeypatch undoes it after)


def _registry() -> Any:
    from echoagent.tools._plugins import default_registry

    return default_registry()
