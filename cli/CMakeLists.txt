# Filled in by the work that owns this folder.
