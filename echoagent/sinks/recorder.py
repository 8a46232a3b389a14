"""`Recorder`: a sink that writes a session to disk as it goes, crash-safe.

Files in ``out_dir``:
    motion.bvh      the avatar's motion at 60 fps (interpolated from 30 fps)
    audio.wav       what the user heard (speech + music), 24 kHz mono 16-bit
    face.csv        ARKit blendshape weights per 30 fps frame (time + 52 named columns)
    timeline.jsonl  every packet header and event, in arrival order (flushes included)
    replay.html     a self-contained page that plays all of the above in sync
    packets.journal every packet's audio, motion and face, appended as it arrives
                    (``echoagent.sinks.journal``); the media files are made from it

Packets may arrive ahead of playout; a ``flush`` drops every packet from a sequence
number on, and the regenerated packets that follow take their place. The media files hold
what was finally played.

While a session runs, ``packets.journal`` and ``timeline.jsonl`` are append-only and each
record reaches the OS when it arrives (fsync at most every ``sync_interval`` seconds). At
`close` the media files are written from the journal, each to a temporary name and then
renamed, so a reader never sees half a file. If the process dies before that (SIGKILL, a
power cut), `recover_recording` (``echoagent recover DIR``) writes them from the journal:
every packet whose record was finished.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np

from echoagent.constants import FPS, RENDER_FPS, SAMPLE_RATE
from echoagent.motion.clip import MotionClip
from echoagent.packets import (
    AnyPacketEvent,
    Flush,
    LateStep,
    Packet,
    describe_event,
    event_from_dict,
    event_to_dict,
)
from echoagent.sinks.journal import (
    JOURNAL_NAME,
    JournalPacket,
    JournalWriter,
    encode_flush_record,
    encode_packet_record,
    iter_played,
    played,
    read_journal,
)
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


MEDIA_FILES = {"motion": "motion.bvh", "audio": "audio.wav", "face": "face.csv",
               "replay": "replay.html"}


class Recorder:
    """Sink: appends every packet to the journal as it arrives; writes the media on `close()`."""

    def __init__(self, out_dir: str | Path, title: str = "echoagent session",
                 sync_interval: float = 1.0) -> None:
        self.out_dir = Path(out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self.title = title
        # A new recording replaces an old one in the same folder, never mixes with it.
        (self.out_dir / JOURNAL_NAME).unlink(missing_ok=True)
        self._journal: JournalWriter | None = JournalWriter(self.out_dir / JOURNAL_NAME, sync_interval)
        self._timeline: IO[str] | None = (self.out_dir / "timeline.jsonl").open(
            "w", encoding="utf-8", buffering=1  # line-buffered: each row reaches the OS
        )
        self._closed = False
        self.files: dict[str, Path] = {}

    # -- Sink protocol -------------------------------------------------------------
    async def on_packet(self, packet: Packet) -> None:
        if self._journal is not None:
            self._journal.append(encode_packet_record(_journal_packet(packet)))
        self._log({"type": "packet", **packet.header()})

    async def on_flush(self, from_seq: int) -> None:
        if self._journal is not None:
            self._journal.append(encode_flush_record(from_seq))
        self._log({"type": "flush", "from_seq": from_seq})

    async def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self.sync()
        if self._journal is not None:
            self._journal.close()
            self._journal = None
        if self._timeline is not None:
            self._timeline.close()
            self._timeline = None
        self.files = self.write_media()

    # -------------------------------------------------------------------------------
    def sync(self) -> None:
        """Force what was recorded so far onto the disk (fsync)."""
        if self._timeline is not None:
            self._timeline.flush()
            os.fsync(self._timeline.fileno())
        if self._journal is not None:
            self._journal.sync()

    def _log(self, record: dict[str, Any]) -> None:
        if self._timeline is not None:
            self._timeline.write(json.dumps(record, default=str) + "\n")

    def write_media(self) -> dict[str, Path]:
        return write_recording_media(self.out_dir, title=self.title)

    def played_packets(self) -> list[Packet]:
        """The packets as played so far (flushes applied), read back from the journal."""
        if self._journal is not None:
            self._journal.sync()
        return [_packet(p) for p in iter_played(self.out_dir / JOURNAL_NAME)]


def _packet(p: JournalPacket) -> Packet:
    from echoagent.generator.base import MotionChunk

    return Packet(p.seq, p.pts, p.audio, MotionChunk(p.root_pos, p.rotations, p.face),
                  tuple(_typed_events(p.events)))


def _journal_packet(packet: Packet) -> JournalPacket:
    return JournalPacket(
        packet.seq, packet.pts, np.asarray(packet.audio, np.float32),
        packet.motion.root_pos, packet.motion.rotations, packet.motion.face,
        tuple(event_to_dict(e) for e in packet.events),
    )


def _typed_events(records: tuple[dict[str, Any], ...]) -> Iterator[AnyPacketEvent]:
    """The journal's event dicts as typed events; a kind this version does not know (a
    journal written by a newer one) is left out of the replay's timeline, not fatal."""
    for record in records:
        try:
            yield event_from_dict(record)
        except (TypeError, ValueError):
            continue


@contextmanager
def _atomic(path: Path) -> Iterator[Path]:
    """A temporary path next to ``path``; renamed over it once the writer is done."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        yield tmp
        with tmp.open("rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_recording_media(out_dir: str | Path, title: str = "echoagent session") -> dict[str, Path]:
    """Write motion.bvh, audio.wav, face.csv and replay.html from ``out_dir``'s journal,
    each atomically. Returns the files written (none when nothing was played)."""
    from echoagent.audio.wav import write_wav
    from echoagent.motion.bvh import write_bvh
    from echoagent.motion.face import ARKIT_BLENDSHAPES

    out_dir = Path(out_dir)
    packets = list(iter_played(out_dir / JOURNAL_NAME))
    if not packets:
        return {}
    clip = MotionClip(
        np.concatenate([p.root_pos for p in packets]).astype(np.float32),
        np.concatenate([p.rotations for p in packets]).astype(np.float32),
        FPS,
    )
    face = np.concatenate([p.face for p in packets]).astype(np.float32)
    audio = np.concatenate([p.audio for p in packets]).astype(np.float32)
    files = {name: out_dir / f for name, f in MEDIA_FILES.items()}
    with _atomic(files["motion"]) as tmp:
        write_bvh(tmp, clip, fps=RENDER_FPS)
    with _atomic(files["audio"]) as tmp:
        write_wav(tmp, audio, SAMPLE_RATE)
    with _atomic(files["face"]) as tmp, tmp.open("w", encoding="utf-8") as f:
        f.write("time," + ",".join(ARKIT_BLENDSHAPES) + "\n")
        for i, row in enumerate(face):
            f.write(f"{i / FPS:.4f}," + ",".join(f"{v:.4f}" for v in row) + "\n")
    timeline = [
        TimelineEntry(p.pts, e.type, describe_event(e))
        for p in packets
        for e in _typed_events(p.events)
        if not isinstance(e, Flush | LateStep)  # bookkeeping, not part of the story
    ]
    with _atomic(files["replay"]) as tmp:
        write_replay_html(tmp, clip, face, audio, SAMPLE_RATE, timeline, title=title)
    return files


@dataclass(frozen=True)
class Recovery:
    """What `recover_recording` found and wrote."""

    packets: int  # packets in the media files (finished records, flushes applied)
    records: int  # finished journal records (packets and flushes)
    torn_bytes: int  # bytes at the journal's end that a crash left unfinished
    files: dict[str, Path]
    seconds: float = 0.0  # audio (and motion) in the media files, whatever the step size


def recover_recording(out_dir: str | Path, title: str = "echoagent session (recovered)") -> Recovery:
    """Rebuild a recording whose process died before `Recorder.close` (SIGKILL, power
    cut): every finished packet in the journal goes into the media files. Safe to run on
    a finished recording too (it writes the same files again)."""
    from echoagent.errors import ConfigurationError

    out_dir = Path(out_dir)
    journal = out_dir / JOURNAL_NAME
    if not journal.is_file():
        raise ConfigurationError(f"{out_dir} holds no {JOURNAL_NAME}: not a recording made by "
                                 "Recorder (or made before recordings had a journal)")
    records, torn = read_journal(journal)
    files = write_recording_media(out_dir, title=title)
    kept = played(records)
    seconds = sum(p.audio.size for p in kept) / SAMPLE_RATE
    return Recovery(len(kept), len(records), torn, files, seconds)
