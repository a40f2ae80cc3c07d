# Filled in by the off-screen rendering work (issue 3).
