"""`Recorder`: a sink that writes a session to disk.

Files in ``out_dir``:
    motion.bvh      the avatar's motion at 60 fps (interpolated from 30 fps)
    audio.wav       what the user heard (speech + music), 24 kHz mono 16-bit
    face.csv        ARKit blendshape weights per 30 fps frame (time + 52 named columns)
    timeline.jsonl  every packet header and event, in arrival order (flushes included)
    replay.html     a self-contained page that plays all of the above in sync

Packets may arrive ahead of playout; a ``flush`` drops every packet from a sequence
number on, and the regenerated packets that follow take their place. The media files hold
what was finally played.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import IO, Any

import numpy as np

from echoagent.constants import FPS, RENDER_FPS, SAMPLE_RATE
from echoagent.motion.clip import MotionClip
from echoagent.packets import Flush, LateStep, Packet, describe_event
from echoagent.sinks.replay import TimelineEntry, write_replay_html


def read_timeline(path: str | Path) -> tuple[list[dict[str, Any]], list[int]]:
    """A recorded ``timeline.jsonl`` as played: (final packet headers in seq order, the
    flushes' from_seq). A flush drops the packets from its seq on, as it did live."""
    packets: dict[int, dict[str, Any]] = {}
    flushes: list[int] = []
    with Path(path).open(encoding="utf-8") as f:
        for row in f:
            record = json.loads(row)
            if record.get("type") == "flush":
                flushes.append(int(record["from_seq"]))
                for seq in [s for s in packets if s >= record["from_seq"]]:
                    del packets[seq]
            elif record.get("type") == "packet":
                packets[int(record["seq"])] = record
    return [packets[s] for s in sorted(packets)], flushes


class Recorder:
    """Sink: collects packets, writes the recording on `close()`."""

    def __init__(self, out_dir: str | Path, title: str = "echoagent session") -> None:
        self.out_dir = Path(out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self.title = title
        self._packets: dict[int, Packet] = {}
        self._timeline: IO[str] | None = (self.out_dir / "timeline.jsonl").open("w", encoding="utf-8")
        self._closed = False

    # -- Sink protocol -------------------------------------------------------------
    async def on_packet(self, packet: Packet) -> None:
        self._packets[packet.seq] = packet
        self._log({"type": "packet", **packet.header()})

    async def on_flush(self, from_seq: int) -> None:
        for seq in [s for s in self._packets if s >= from_seq]:
            del self._packets[seq]
        self._log({"type": "flush", "from_seq": from_seq})

    async def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self._timeline is not None:
            self._timeline.close()
            self._timeline = None
        self.write_media()

    # -------------------------------------------------------------------------------
    def _log(self, record: dict[str, Any]) -> None:
        if self._timeline is not None:
            self._timeline.write(json.dumps(record, default=str) + "\n")

    def played_packets(self) -> list[Packet]:
        return [self._packets[s] for s in sorted(self._packets)]

    def write_media(self) -> None:
        from echoagent.audio.wav import write_wav
        from echoagent.motion.bvh import write_bvh
        from echoagent.motion.face import ARKIT_BLENDSHAPES

        packets = self.played_packets()
        if not packets:
            return
        clip = MotionClip(
            np.concatenate([p.motion.root_pos for p in packets]).astype(np.float32),
            np.concatenate([p.motion.rotations for p in packets]).astype(np.float32),
            FPS,
        )
        face = np.concatenate([p.motion.face for p in packets]).astype(np.float32)
        audio = np.concatenate([p.audio for p in packets]).astype(np.float32)
        write_bvh(self.out_dir / "motion.bvh", clip, fps=RENDER_FPS)
        write_wav(self.out_dir / "audio.wav", audio, SAMPLE_RATE)
        with (self.out_dir / "face.csv").open("w", encoding="utf-8") as f:
            f.write("time," + ",".join(ARKIT_BLENDSHAPES) + "\n")
            for i, row in enumerate(face):
                f.write(f"{i / FPS:.4f}," + ",".join(f"{v:.4f}" for v in row) + "\n")
        timeline = [
            TimelineEntry(p.pts, e.type, describe_event(e))
            for p in packets
            for e in p.events
            if not isinstance(e, Flush | LateStep)  # bookkeeping, not part of the story
        ]
        write_replay_html(
            self.out_dir / "replay.html", clip, face, audio, SAMPLE_RATE, timeline, title=self.title
        )
