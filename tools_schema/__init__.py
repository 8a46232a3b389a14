"""JSON Schema (draft 2020-12) documents of echoagent's built-in tools, shipped as data."""
