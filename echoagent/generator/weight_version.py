"""When to rebuild what was derived from a model's weights (the inference fast paths)."""

from __future__ import annotations

import torch
from torch import nn


class WeightsVersion:
    """A fingerprint of a module tree's tensors that changes when any parameter or buffer
    is updated in place (an optimizer step, `load_state_dict`), replaced or moved. The
    modules are listed once: walking the tree for `parameters()` on every call cost the
    streaming decoder a tenth of its time."""

    def __init__(self, *roots: nn.Module, buffers: tuple[str, ...] | None = None) -> None:
        """``buffers``: the names of the buffers to watch (default: all of them)."""
        self.slots: list[tuple[dict[str, torch.Tensor | None], str]] = []
        for m in (m for r in roots for m in r.modules()):
            self.slots += [(m._parameters, name) for name in m._parameters]  # type: ignore[misc]
            self.slots += [(m._buffers, name) for name in m._buffers
                           if buffers is None or name in buffers]
        self.key = self.current_key()

    def current_key(self) -> list[tuple[int, int, int] | None]:
        return [None if t is None else (id(t), t.data_ptr(), t._version)
                for t in (d.get(name) for d, name in self.slots)]

    def current(self) -> bool:
        return self.current_key() == self.key
