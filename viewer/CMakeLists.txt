# Filled in by the viewer work (issue 4).
