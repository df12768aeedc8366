# Tests of the offscreen stage (filled in with the stage).
