"""`ViewerTap`: a `MotionGenerator` wrapper that shows a motion server's newest session in a
`LiveViewer` (``echoagent serve --viewer``), and lets the page's action buttons steer it.

It is not a sink: it sits between the server and its generator. The buttons go through the
same pieces as `MotionClient.send_action`: the `ExemplarCache` tokenizes each action once,
and the timeline reducer (`apply_requests`) decides per step which exemplar drives the
motion (a gesture for its duration, then the posture it falls back to), with the same
``action_started`` / ``action_ended`` events. Music is mixed by the client session, which
the server never sees, so the music buttons answer with an error.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from echoagent.audio.player import MusicPlayer
from echoagent.client.exemplars import ExemplarCache
from echoagent.client.timeline import (
    Request,
    StepState,
    action_result,
    apply_requests,
    start_action,
)
from echoagent.constants import StepSize
from echoagent.errors import ToolError
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorInfo,
    GeneratorSession,
    MotionChunk,
    MotionGenerator,
)
from echoagent.packets import ActionStarted, AnyPacketEvent, Packet

if TYPE_CHECKING:
    from echoagent.motion.clip import MotionClip
    from echoagent.sinks.viewer import LiveViewer
    from echoagent.tools import ActionLibrary


class _TapSession:
    """One served session; only the tap's current one reaches the page."""

    def __init__(self, tap: ViewerTap, inner: GeneratorSession, step: StepSize) -> None:
        self.tap, self.inner, self.seq, self.step_size = tap, inner, 0, step

    @property
    def steps_done(self) -> int:
        return int(self.inner.steps_done)

    async def step(self, audio: npt.NDArray[np.float32], control: Control | None = None) -> MotionChunk:
        shown = self.tap.current is self
        events: list[AnyPacketEvent] = []
        if shown:
            control, events = self.tap._control_at(self.seq, control)
        chunk = await self.inner.step(audio, control)
        if shown:
            packet = Packet(self.seq, self.step_size.pts(self.seq), np.asarray(audio, np.float32), chunk,
                            tuple(events))
            await self.tap.viewer.on_packet(packet)
        self.seq += 1
        return chunk

    async def rollback(self, n_steps: int) -> None:
        await self.inner.rollback(n_steps)
        self.seq -= n_steps
        if self.tap.current is self:
            await self.tap.viewer.on_flush(self.seq)

    async def close(self) -> None:
        await self.inner.close()


class ViewerTap:
    """Wraps the server's generator; the newest client session plays in the page.

        viewer = await LiveViewer(port=8780).start()
        server = MotionServer(ViewerTap(LocalGenerator(), viewer), port=8765)
    """

    def __init__(self, inner: MotionGenerator, viewer: LiveViewer,
                 actions: ActionLibrary | None = None) -> None:
        self.inner = inner
        self.viewer = viewer
        self.current: _TapSession | None = None
        self.exemplars = ExemplarCache(inner, actions)
        self._player = MusicPlayer()
        self._reset()

    def _reset(self) -> None:
        self._state = StepState(self._player.initial_state())
        self._requests: list[Request] = []
        self._client_action: str | None = None  # the served client's own last action

    # -- AvatarControl, for the viewer's buttons ------------------------------------

    async def send_action(self, action: str) -> dict[str, Any]:
        spec = self.exemplars.action(action)
        step = self.current.step_size if self.current is not None else StepSize()
        request = start_action(action, spec.kind, spec.duration_s,
                               await self.exemplars.get(action), step)
        self._requests.append(request)
        return action_result(request, self.current.seq if self.current is not None else 0, step)

    async def play_music(self, title: str | None = None) -> dict[str, Any]:
        raise ToolError("music is mixed by the client session; the motion server only hears its audio")

    async def stop_music(self) -> dict[str, Any]:
        return await self.play_music()

    def _control_at(self, seq: int, control: Control | None) -> tuple[Control | None, list[AnyPacketEvent]]:
        """The control of step ``seq``: the client's own action wins; otherwise the button's."""
        requests, self._requests = self._requests, []
        self._state, events = apply_requests(self._state, requests, seq, self._player)
        if control is not None and control.exemplar is not None:
            name = control.exemplar.name
            if name != self._client_action:
                self._client_action = name
                spec = self.exemplars.actions.get(name)
                events.append(ActionStarted(name, spec.kind if spec is not None else "gesture", seq))
            return control, events
        running = self._state.running
        if running is None:
            return control, events
        return Control(exemplar=running.exemplar, reset=bool(control is not None and control.reset)), events

    # -- MotionGenerator ------------------------------------------------------------

    @property
    def info(self) -> GeneratorInfo:
        return self.inner.info

    async def open(self, config: GeneratorConfig | None = None) -> _TapSession:
        cfg = config or GeneratorConfig()
        session = _TapSession(self, await self.inner.open(cfg), cfg.step)
        self.current = session
        self._reset()
        await self.viewer.reset()
        return session

    async def encode_exemplar(self, name: str, clip: MotionClip) -> Exemplar:
        return await self.inner.encode_exemplar(name, clip)

    async def aclose(self) -> None:
        await self.inner.aclose()


__all__ = ["ViewerTap"]
