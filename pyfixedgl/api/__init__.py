"""GL entry points. Each is thin: coerce and validate arguments, then change context
state, append to the current batch, or hand a batch to the pipeline."""
