"""The study as files: the integrity of a results tree and the cost of a command before it
runs."""
