# The vigil command.
