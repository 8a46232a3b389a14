"""When to rebuild what was derived from a model's weights (the inference fast paths)."""

from __future__ import annotations

from torch import nn


class WeightsVersion:
    """A fingerprint of a module tree's tensors that changes when any parameter or buffer
    is updated in place (an optimizer step, `load_state_dict`), replaced or moved. The
    modules are listed once: walking the tree for `parameters()` on every call cost the
    streaming decoder a tenth of its time."""

    def __init__(self, *roots: nn.Module) -> None:
        self.modules = [m for r in roots for m in r.modules()]
        self.key = self.current_key()

    def current_key(self) -> tuple[tuple[int, int, int], ...]:
        return tuple((id(t), t.data_ptr(), t._version) for m in self.modules
                     for t in (*m._parameters.values(), *m._buffers.values()) if t is not None)

    def current(self) -> bool:
        return self.current_key() == self.key
