"""`Packet`: one step of time-aligned audio + motion + face, the output of a session.

A renderer that plays packets in ``pts`` order is in sync by construction: the audio in a
packet is exactly the audio its frames were generated from.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.generator.base import MotionChunk


@dataclass(frozen=True)
class PacketEvent:
    """Something that happened at this packet's time.

    kinds: ``action_started``, ``action_ended``, ``music_started``, ``music_stopped``,
    ``flush`` (drop every packet with seq >= data["from_seq"]), ``interruption``,
    ``tool_call``, ``tool_result``, ``agent_transcript``, ``user_transcript``,
    ``late_step``, ``generator_error``, ``agent_error``, ``disconnected``, ``reconnected``.
    """

    kind: str
    data: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class Packet:
    seq: int  # step index on the session's playout clock, contiguous from 0
    pts: float  # presentation time in seconds = seq * STEP_SECONDS
    audio: npt.NDArray[np.float32]  # (6400,) what the user hears for this step (speech + music)
    motion: MotionChunk  # the 8 frames generated from that audio
    events: tuple[PacketEvent, ...] = ()

    @property
    def face(self) -> npt.NDArray[np.float32]:
        return self.motion.face

    def header(self) -> dict[str, Any]:
        """JSON-friendly summary (for timelines and logs). Each event is flattened to
        ``{"kind": ..., **data}``; a data field that is itself called ``kind`` (as in
        ``action_started``'s ``kind: gesture``) is written as ``<first word>_kind``."""
        events = []
        for e in self.events:
            data = {(f"{e.kind.split('_')[0]}_kind" if k == "kind" else k): v for k, v in e.data.items()}
            events.append({"kind": e.kind, **data})
        return {"seq": self.seq, "pts": round(self.pts, 6), "events": events}
