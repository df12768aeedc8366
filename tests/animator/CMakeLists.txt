# Tests of the animator stage (filled in with the stage).
