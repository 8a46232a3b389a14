"""echoagent.sim."""
