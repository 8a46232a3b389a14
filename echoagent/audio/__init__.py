"""echoagent.audio."""
