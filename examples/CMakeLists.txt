# Example programs (built in CI).
