# The offscreen stage (filled in with its issue).
