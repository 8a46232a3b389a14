"""echoagent.eval."""
