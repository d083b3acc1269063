"""Frame sources. Only `sources.realsense` imports pyrealsense2, and only when it is chosen."""
