"""echoagent.tools."""
