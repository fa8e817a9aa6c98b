# Filled in by the ga work.
