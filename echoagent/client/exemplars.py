"""`ExemplarCache`: each action's exemplar clip, loaded and tokenized once per client."""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import anyio

from echoagent.errors import ToolError
from echoagent.generator.base import Exemplar, MotionGenerator

if TYPE_CHECKING:
    from echoagent.tools import Action, ActionLibrary

log = logging.getLogger("echoagent.client")


class ExemplarCache:
    """actions: the `ActionLibrary` names resolve in (default: the built-in registry's).
    loader: ``ref -> MotionClip`` (default `echoagent.motion.exemplars.load_exemplar`)."""

    def __init__(self, generator: MotionGenerator, actions: ActionLibrary | None = None,
                 loader: Callable[[str], Any] | None = None) -> None:
        self.generator = generator
        self._actions = actions
        self._loader = loader
        self._cache: dict[str, Exemplar] = {}
        self._refs: dict[str, Exemplar] = {}  # exemplars by clip reference (not actions)
        self._locks: dict[str, anyio.Lock] = {}

    def __len__(self) -> int:
        return len(self._cache)

    @property
    def actions(self) -> ActionLibrary:
        if self._actions is None:
            from echoagent.tools import default_registry

            self._actions = default_registry().actions
        return self._actions

    def action(self, name: str) -> Action:
        """The action called ``name``; a ToolError listing every action otherwise."""
        action = self.actions.get(name)
        if action is None:
            raise ToolError(f"unknown action {name!r}; available: {', '.join(self.actions.names())}")
        return action

    async def get(self, name: str) -> Exemplar:
        """The exemplar tokens of action ``name``: tokenized once, then cached."""
        cached = self._cache.get(name)
        if cached is not None:
            return cached
        async with self._locks.setdefault(name, anyio.Lock()):
            cached = self._cache.get(name)
            if cached is not None:
                return cached
            action = self.action(name)
            try:
                clip = await self._load(action.exemplar)
            except Exception as err:
                raise ToolError(f"action {name!r}: cannot load its exemplar clip: {err}") from err
            exemplar = await self.generator.encode_exemplar(name, clip)
            self._cache[name] = exemplar
            return exemplar

    async def _load(self, ref: str) -> Any:
        """The clip of ``ref``, loaded off the event loop."""
        loader = self._loader
        if loader is None:
            from echoagent.motion.exemplars import load_exemplar

            loader = load_exemplar
        return await anyio.to_thread.run_sync(loader, ref)

    async def load_ref(self, name: str, ref: str) -> Exemplar | None:
        """The exemplar of a clip reference that is not an action (the listening clip),
        tokenized once; None, logged, when it cannot be loaded or tokenized."""
        cached = self._refs.get(ref)
        if cached is not None:
            return cached
        try:
            exemplar = await self.generator.encode_exemplar(name, await self._load(ref))
        except Exception as err:  # the stream goes on without it
            log.warning("cannot load the %s exemplar %r: %s", name, ref, err)
            return None
        self._refs[ref] = exemplar
        return exemplar

    async def prefetch(self, names: list[str] | None = None) -> int:
        """Tokenize the exemplars of ``names`` (default: every action), one after another;
        a clip that fails to load is logged and skipped. Returns how many are cached."""
        for name in names if names is not None else list(self.actions.names()):
            try:
                await self.get(name)
            except ToolError as err:
                log.warning("cannot prefetch the exemplar of %s: %s", name, err)
        return len(self._cache)
