"""Avatars: the renderer stream, the default VRM body, fixtures and animation exports.

* `echoagent.avatar.stream`: the versioned message format renderers play
  (``docs/avatar-stream.md``).
* `echoagent.avatar.axes`: converting its positions/rotations to Unity's or Unreal's axes.

The glTF/VRM parts need the ``avatar`` extra (``pygltflib``) and are imported on use.
"""
