"""echoagent.sinks."""
