"""The four MARVIN-Z services and their shared runtime."""
