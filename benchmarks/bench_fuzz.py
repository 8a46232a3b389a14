"""Fuzzing at volume: the agent translators and the motion server's protocol on a real socket.

    .venv/bin/python benchmarks/bench_fuzz.py                       # 20,000 frames each
    .venv/bin/python benchmarks/bench_fuzz.py --frames 50000 --server-frames 20000 --json out.json

1. ``translators``: ``--frames`` frames per protocol (ElevenLabs, OpenAI Realtime) into a
   fresh translator every 100 frames. Each frame is a real one from the test cassettes,
   mutated (truncated, a flipped byte, a value swapped for a wrong type, a huge number,
   NaN, a deep nesting or a long string; a key dropped; the ``type`` of another message;
   sent as binary), or plain random text or bytes, or left valid between the bad ones.
   Counted: frames, events, ``AgentError``s, frames that raised (a crash), frames caught
   only by the translator's safety net (``translator_error``: a bug it survived), and
   replies that are not JSON.
2. ``server``: a `MotionServer` (FakeGenerator) on a loopback port. ``--fuzzers``
   connections interleave ``--server-frames`` bad frames (truncated JSON, wrong types,
   huge numbers, unknown message kinds, unknown binary kinds, binary where text is
   expected and text where binary is, malformed STEP and EXEM frames, random bytes, an
   oversized frame) with valid ones, some before ``open`` and some after; each frame
   waits for its answer. Meanwhile ``--bystanders`` well-behaved `RemoteGenerator`
   sessions step on. Counted: answers by error code, closes, frames that got no answer
   (a hang), ``internal`` errors (a bug the server survived), the bystanders' steps and
   failures, and whether the server still serves a new session at the end.

Exit status 1 when any crash, hang, safety-net catch or bystander failure was counted.
"""

from __future__ import annotations

import argparse
import base64
import contextlib
import json
import logging
import math
import random
import struct
import sys
import time
from collections import Counter
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import anyio
import numpy as np
from websockets.asyncio.client import ClientConnection, connect
from websockets.exceptions import ConnectionClosed

from echoagent import protocol as p
from echoagent.constants import SAMPLES_PER_STEP
from echoagent.generator.remote import RemoteGenerator
from echoagent.server import MotionServer, ServerLimits
from echoagent.testing import FakeGenerator

ROOT = Path(__file__).resolve().parent.parent
CASSETTES = ROOT / "tests" / "adapters" / "cassettes"

# --- mutations of a JSON message ------------------------------------------------------------


def _deep(depth: int) -> Any:
    value: Any = 0
    for _ in range(depth):
        value = [value]
    return value


WRONG_VALUES: list[Callable[[random.Random], Any]] = [
    lambda r: None,
    lambda r: r.choice([True, False]),
    lambda r: r.choice([-1, 0, 1, -(2**31), 2**31, 2**63, -(2**63) - 1]),
    lambda r: 10 ** r.randint(20, 400),  # huge integers (JSON allows any length)
    lambda r: r.choice([1e308, -1e308, 5e-324, 1.5, -0.0]),
    lambda r: r.choice([math.nan, math.inf, -math.inf]),
    lambda r: "",
    lambda r: "x" * r.choice([1, 1000, 100_000]),
    lambda r: "".join(chr(r.randint(0, 0xD7FF)) for _ in range(r.randint(1, 20))),
    lambda r: r.choice(["AAAA", "@@@@", "=", "pcm_0", "ulaw_8000", "pcm_-1", "pcm_99999999"]),
    lambda r: [],
    lambda r: {},
    lambda r: [r.random() for _ in range(r.randint(1, 10))],
    lambda r: {"type": r.choice(["", "x", None, 7])},
    lambda r: _deep(r.randint(10, 400)),
]


def _paths(obj: Any, prefix: tuple[Any, ...] = ()) -> Iterator[tuple[Any, ...]]:
    """Every path to a value in a JSON value."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield (*prefix, k)
            yield from _paths(v, (*prefix, k))
    elif isinstance(obj, list):
        for i, v in enumerate(obj[:8]):
            yield (*prefix, i)
            yield from _paths(v, (*prefix, i))


def _set(obj: Any, path: tuple[Any, ...], value: Any, delete: bool = False) -> None:
    for key in path[:-1]:
        obj = obj[key]
    if delete and isinstance(obj, dict):
        del obj[path[-1]]
    else:
        obj[path[-1]] = value


def mutate(r: random.Random, msg: dict[str, Any], types: list[str]) -> str | bytes:
    """One bad (or, rarely, still valid) frame made from ``msg``."""
    choice = r.randrange(10)
    text = json.dumps(msg)
    if choice == 0:  # truncated
        return text[: r.randrange(max(1, len(text)))]
    if choice == 1:  # a flipped byte, possibly invalid UTF-8: sent as binary
        raw = bytearray(text.encode())
        i = r.randrange(len(raw))
        raw[i] ^= 1 << r.randrange(8)
        return bytes(raw)
    if choice == 2:  # binary where text is expected
        return text.encode()
    if choice == 3:  # plain garbage
        return r.choice([
            lambda: bytes(r.getrandbits(8) for _ in range(r.randint(0, 64))),
            lambda: "".join(chr(r.randint(32, 126)) for _ in range(r.randint(0, 64))),
            lambda: json.dumps(WRONG_VALUES[r.randrange(len(WRONG_VALUES))](r)),
            lambda: "",
        ])()
    obj = json.loads(text)
    paths = list(_paths(obj))
    if choice == 4 and paths:  # a key dropped
        _set(obj, r.choice(paths), None, delete=True)
    elif choice == 5:  # another message's type on this body
        obj["type"] = r.choice(types)
    elif choice in (6, 7, 8) and paths:  # a wrong type, a huge number, ...
        for _ in range(r.randint(1, 3)):
            _set(obj, r.choice(paths), WRONG_VALUES[r.randrange(len(WRONG_VALUES))](r))
            paths = list(_paths(obj))
            if not paths:
                break
    # choice 9: left valid (real conversations mix good frames in)
    try:
        return json.dumps(obj, allow_nan=True)
    except (RecursionError, ValueError):
        return text[:-1]


# --- 1. the translators -----------------------------------------------------------------------


def _cassette_frames(name: str) -> list[dict[str, Any]]:
    frames = []
    for line in (CASSETTES / name).read_text(encoding="utf-8").splitlines():
        row = json.loads(line)
        if isinstance(row.get("recv"), dict):
            frames.append(row["recv"])
    return frames


def fuzz_translator(name: str, make: Callable[[], Any], cassette: str, n_frames: int,
                    seed: int) -> dict[str, Any]:
    from echoagent.events import AgentError

    r = random.Random(seed)
    seeds = _cassette_frames(cassette)
    types = sorted({str(m.get("type")) for m in seeds}) + ["nonsense", "error"]
    counts: Counter[str] = Counter()
    crashes: Counter[str] = Counter()
    safety_net: Counter[str] = Counter()
    t0 = time.perf_counter()
    tr = None
    for i in range(n_frames):
        if i % 100 == 0:
            tr = make()
            tr.start()
        assert tr is not None
        frame = mutate(r, r.choice(seeds), types)
        counts["frames"] += 1
        try:
            events = tr.receive(frame)
            for out in tr.data_to_send():
                try:
                    json.loads(out)
                except ValueError:
                    counts["replies_not_json"] += 1
        except Exception as err:  # a crash: what the benchmark is looking for
            crashes[f"{type(err).__name__}: {str(err)[:80]}"] += 1
            continue
        for ev in events:
            counts["events"] += 1
            if isinstance(ev, AgentError):
                counts["agent_errors"] += 1
                if ev.code == "translator_error":
                    safety_net[ev.message[:100]] += 1
    return {"protocol": name, "frames": counts["frames"], "events": counts["events"],
            "agent_errors": counts["agent_errors"], "crashes": sum(crashes.values()),
            "crash_kinds": dict(crashes), "safety_net": sum(safety_net.values()),
            "safety_net_kinds": dict(safety_net), "replies_not_json": counts["replies_not_json"],
            "seconds": round(time.perf_counter() - t0, 2)}


# --- 2. the motion server on a real socket ----------------------------------------------------


_RANDOM = object()


def _step_frame(r: random.Random, seq: Any = _RANDOM, samples: int = SAMPLES_PER_STEP,
                control: Any = None) -> bytes:
    header: dict[str, Any] = {"seq": r.randrange(1 << 20) if seq is _RANDOM else seq}
    if control is not None:
        header["control"] = control
    audio = np.asarray([r.uniform(-1, 1) for _ in range(4)] * (samples // 4) + [0.0] * (samples % 4),
                       np.float32)
    return p.encode_binary(p.KIND_STEP, header, audio)


def _valid_frames(r: random.Random) -> list[str | bytes]:
    return [
        json.dumps({"type": "ping", "t": r.random()}),
        json.dumps({"type": "open", "version": 1}),
        json.dumps({"type": "rollback", "n": r.randint(0, 3)}),
        _step_frame(r),
    ]


def bad_server_frame(r: random.Random) -> tuple[str, str | bytes]:
    """(category, frame): one frame the server must answer with an error (or a close)."""
    controls = [{"type": "open", "version": 1, "config": {"temperature": 0.8}},
                {"type": "rollback", "n": 2}, {"type": "ping", "t": 1.0}, {"type": "close"}]
    k = r.randrange(12)
    if k == 0:
        text = json.dumps(r.choice(controls))
        return "truncated JSON", text[: r.randrange(len(text))]
    if k == 1:
        wrong = r.choice(["2", 1.5, None, True, [], {}, -1, "", [2], {"n": 2}, math.nan])
        return "wrong types", json.dumps(r.choice([
            {"type": "rollback", "n": wrong},
            {"type": "open", "version": r.choice(["1", 1.0, True, None, [1], {}, 0, 2])},
            {"type": "open", "config": r.choice([[], "fast", 3, True])},
            {"type": "open", "config": {r.choice(["temperature", "top_k", "seed", "exemplar_strength",
                                                  "exemplar_guidance"]): r.choice(["hot", [], {}, None])}},
            {"type": r.choice([1, None, True, [], {"type": "open"}])},
        ]), allow_nan=True)
    if k == 2:
        big = r.choice([10 ** r.randint(20, 300), 1e308, -(10**30), 2**63])
        return "huge numbers", r.choice([
            json.dumps({"type": "rollback", "n": big}),
            json.dumps({"type": "open", "version": big}),
            json.dumps({"type": "open", "config": {r.choice(["seed", "max_rollback_steps"]): big}}),
            json.dumps({"type": "open", "config": {"temperature": r.choice([1e400, -1e400])}}),
        ])
    if k == 3:
        return "unknown message kinds", json.dumps({"type": r.choice(
            ["hello", "opened", "motion", "error", "", "OPEN", "step", "x" * 300, "🙂"])})
    if k == 4:
        return "unknown binary kinds", p.encode_binary(r.choice([b"MOTN", b"ABCD", b"\0\0\0\0",
                                                                 b"step"]), {"seq": 1})
    if k == 5:
        return "binary where text is expected", json.dumps(r.choice(controls[:3])).encode()
    if k == 6:
        return "text where binary is expected", r.choice([
            base64.b64encode(_step_frame(r)).decode(), _step_frame(r).decode("latin-1")])
    if k == 7:
        frame = _step_frame(r)
        return "malformed STEP", r.choice([
            frame[: r.randrange(8, len(frame))],  # cut short (payload not whole floats)
            frame[:4] + struct.pack("<I", 10**6) + frame[8:],  # header length past the end
            frame[:8] + b"\xff" + frame[9:],  # header not JSON
            _step_frame(r, samples=r.choice([0, 1, 6399, 6401, 12800])),
            _step_frame(r, seq=r.choice(["1", None, 1.5, [1]])),
            _step_frame(r, control=r.choice([7, "reset", {"exemplar": {"name": 3, "tokens": "x"}},
                                             {"exemplar": {"name": "a", "tokens": [[1e30]]}},
                                             {"exemplar": {"name": "a", "tokens": [[1e30, 1, 1]]}},
                                             {"exemplar": {"name": "a", "tokens": [[-5, 1, 1]]}},
                                             {"exemplar": {"name": "a", "tokens": []}},
                                             {"reset": "yes"}])),
        ])
    if k == 8:
        frames = r.choice([0, 1, 4, -3])
        return "malformed EXEM", p.encode_binary(
            p.KIND_EXEMPLAR, r.choice([{}, {"name": "x"}, {"name": "x", "frames": frames},
                                       {"name": "x", "frames": "ten"}, {"frames": 2**70}]),
            np.zeros(r.choice([0, 7, 3 * 4]), np.float32))
    if k == 9:
        return "random bytes", bytes(r.getrandbits(8) for _ in range(r.randint(0, 256)))
    if k == 10:
        return "random text", "".join(chr(r.randint(1, 0xD7FF)) for _ in range(r.randint(0, 128)))
    return "not an object", json.dumps(WRONG_VALUES[r.randrange(12)](r), allow_nan=True)


class _Fuzzer:
    def __init__(self, k: int, server: MotionServer, n_frames: int, seed: int, oversize: int) -> None:
        self.k, self.server, self.n_frames, self.oversize = k, server, n_frames, oversize
        self.r = random.Random(seed)
        self.sent: Counter[str] = Counter()
        self.answers: Counter[str] = Counter()
        self.by_category: dict[str, Counter[str]] = {}
        self.hangs = 0
        self.reconnects = 0

    async def _connect(self) -> ClientConnection:
        ws = await connect(self.server.url, max_size=None, compression=None)
        json.loads(await ws.recv())  # hello
        if self.r.random() < 0.6:  # most fuzz after open, some before it
            await ws.send(json.dumps({"type": "open"}))
            await ws.recv()
        return ws

    async def _answer(self, ws: ClientConnection) -> str:
        try:
            with anyio.fail_after(20):
                msg = await ws.recv()
        except TimeoutError:
            self.hangs += 1
            return "no answer"
        except ConnectionClosed:
            return "closed"
        if isinstance(msg, bytes):
            return "motion"
        reply = json.loads(msg)
        return f"error:{reply['code']}" if reply.get("type") == "error" else str(reply.get("type"))

    async def run(self) -> None:
        ws = await self._connect()
        try:
            for i in range(self.n_frames):
                if i and i % 7 == 0:  # a valid frame now and then: the session goes on
                    category, frame = "valid", self.r.choice(_valid_frames(self.r))
                elif i < self.oversize:
                    category = "oversized frame"
                    frame = b"STEP" + bytes(self.server.limits.max_message_bytes + 1)
                else:
                    category, frame = bad_server_frame(self.r)
                self.sent[category] += 1
                try:
                    await ws.send(frame)
                    answer = await self._answer(ws)
                except ConnectionClosed:
                    answer = "closed"
                self.answers[answer] += 1
                self.by_category.setdefault(category, Counter())[answer] += 1
                if answer in ("closed", "no answer") or (category == "valid" and answer == "closed"):
                    with contextlib.suppress(Exception):
                        await ws.close()
                    ws = await self._connect()
                    self.reconnects += 1
        finally:
            await ws.close()


async def fuzz_server(n_frames: int, fuzzers: int, bystanders: int, seed: int) -> dict[str, Any]:
    internal: list[str] = []

    class _Catch(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            if record.levelno >= logging.ERROR:
                internal.append(record.getMessage())

    handler = _Catch()
    logging.getLogger("echoagent").addHandler(handler)
    # no rate limit to hit: every frame is processed, none turned away for speed
    limits = ServerLimits(max_steps_per_second=1e6, idle_timeout=60)
    t0 = time.perf_counter()
    try:
        async with MotionServer(FakeGenerator(), port=0, limits=limits) as server:
            workers = [_Fuzzer(k, server, n_frames // fuzzers, seed + k, oversize=2 if k == 0 else 0)
                       for k in range(fuzzers)]
            done = anyio.Event()
            bystander: Counter[str] = Counter()

            async def well_behaved(k: int) -> None:
                audio = np.full(SAMPLES_PER_STEP, 0.05 * (k + 1), np.float32)
                async with RemoteGenerator(server.url) as remote:
                    session = await remote.open()
                    while not done.is_set():
                        try:
                            chunk = await session.step(audio)
                        except Exception as err:
                            bystander[f"failed: {type(err).__name__}"] += 1
                            continue
                        bystander["steps"] += 1
                        if chunk.rotations.shape[0] != 8:
                            bystander["wrong shape"] += 1
                        await anyio.sleep(0.01)
                    await session.close()

            async with anyio.create_task_group() as tg:
                for k in range(bystanders):
                    tg.start_soon(well_behaved, k)
                async with anyio.create_task_group() as fz:
                    for w in workers:
                        fz.start_soon(w.run)
                done.set()
            async with RemoteGenerator(server.url) as remote:  # still serving?
                session = await remote.open()
                still_serving = (await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))
                                 ).rotations.shape[0] == 8
                await session.close()
    finally:
        logging.getLogger("echoagent").removeHandler(handler)
    answers: Counter[str] = sum((w.answers for w in workers), Counter())
    sent: Counter[str] = sum((w.sent for w in workers), Counter())
    by_category: dict[str, Counter[str]] = {}
    for w in workers:
        for cat, c in w.by_category.items():
            by_category.setdefault(cat, Counter()).update(c)
    bad = {cat: dict(c) for cat, c in sorted(by_category.items()) if cat != "valid"}
    bad_frames = sum(sum(c.values()) for cat, c in by_category.items() if cat != "valid")
    answered = sum(n for cat, c in by_category.items() if cat != "valid"
                   for a, n in c.items() if a.startswith("error:") or a == "closed")
    return {
        "frames": sum(sent.values()), "bad_frames": bad_frames,
        "bad_answered_with_error_or_close": answered, "answers": dict(answers),
        "by_category": bad, "valid_frames": sent["valid"],
        "valid_answers": dict(by_category.get("valid", Counter())),
        "hangs": sum(w.hangs for w in workers), "reconnects": sum(w.reconnects for w in workers),
        "internal_errors": answers["error:internal"], "error_logs": internal[:5],
        "error_log_count": len(internal), "fuzzers": fuzzers, "bystanders": bystanders,
        "bystander_steps": bystander["steps"],
        "bystander_failures": sum(n for k, n in bystander.items() if k != "steps"),
        "still_serving": still_serving, "seconds": round(time.perf_counter() - t0, 2),
    }


# --- the run ------------------------------------------------------------------------------


def run(args: argparse.Namespace) -> dict[str, Any]:
    from adapters.elevenlabs import ElevenLabsConfig, ElevenLabsTranslator
    from adapters.openai_realtime import OpenAIRealtimeConfig, OpenAIRealtimeTranslator

    logging.getLogger("adapters").setLevel(logging.CRITICAL)  # the safety net logs; counted
    translators = [
        fuzz_translator("elevenlabs", lambda: ElevenLabsTranslator(ElevenLabsConfig(agent_id="a")),
                        "elevenlabs_conversation.jsonl", args.frames, args.seed),
        fuzz_translator("openai_realtime", lambda: OpenAIRealtimeTranslator(OpenAIRealtimeConfig()),
                        "openai_realtime_conversation.jsonl", args.frames, args.seed + 1),
    ]
    server = anyio.run(fuzz_server, args.server_frames, args.fuzzers, args.bystanders, args.seed)
    return {"translators": translators, "server": server}


def failures(result: dict[str, Any]) -> list[str]:
    out = []
    for t in result["translators"]:
        for key in ("crashes", "safety_net", "replies_not_json"):
            if t[key]:
                out.append(f"{t['protocol']}: {t[key]} {key}")
    s = result["server"]
    if s["bad_answered_with_error_or_close"] != s["bad_frames"]:
        out.append(f"server: {s['bad_frames'] - s['bad_answered_with_error_or_close']} bad frames "
                   "answered with something else than an error or a close")
    for key in ("hangs", "internal_errors", "error_log_count", "bystander_failures"):
        if s[key]:
            out.append(f"server: {s[key]} {key}")
    if not s["still_serving"]:
        out.append("server: no longer serving")
    return out


def report(result: dict[str, Any]) -> str:
    rows = ["| protocol | frames | events | AgentErrors | crashes | safety-net catches | time |",
            "|---|---|---|---|---|---|---|"]
    for t in result["translators"]:
        rows.append(f"| {t['protocol']} | {t['frames']} | {t['events']} | {t['agent_errors']} | "
                    f"{t['crashes']} | {t['safety_net']} | {t['seconds']} s |")
    s = result["server"]
    rows += ["", "| motion server: bad frames by category | sent | answers |", "|---|---|---|"]
    for cat, c in s["by_category"].items():
        shown = ", ".join(f"{a} {n}" for a, n in sorted(c.items(), key=lambda kv: -kv[1]))
        rows.append(f"| {cat} | {sum(c.values())} | {shown} |")
    rows += ["", f"server: {s['frames']} frames from {s['fuzzers']} interleaved connections "
             f"({s['bad_frames']} bad, {s['valid_frames']} valid), {s['bad_answered_with_error_or_close']} "
             f"bad ones answered with an error or a close, {s['hangs']} unanswered, "
             f"{s['internal_errors']} internal errors, {s['reconnects']} reconnects after a close; "
             f"{s['bystanders']} bystander sessions: {s['bystander_steps']} steps, "
             f"{s['bystander_failures']} failures; still serving: {s['still_serving']} "
             f"({s['seconds']} s)"]
    bad = failures(result)
    rows += ["", "FAIL: " + "; ".join(bad) if bad else "0 crashes, 0 hangs, 0 internal errors"]
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=20_000, help="frames per translator protocol")
    ap.add_argument("--server-frames", type=int, default=12_000)
    ap.add_argument("--fuzzers", type=int, default=4, help="interleaved fuzzing connections")
    ap.add_argument("--bystanders", type=int, default=2, help="well-behaved sessions alongside")
    ap.add_argument("--seed", type=int, default=14)
    ap.add_argument("--json", default=None)
    args = ap.parse_args(argv)
    result = run(args)
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=2, default=str) + "\n")
    print(report(result))
    return 1 if failures(result) else 0


if __name__ == "__main__":
    sys.exit(main())
