# Filled in by the protocol work.
