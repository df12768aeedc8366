# The animator stage (filled in with its issue).
