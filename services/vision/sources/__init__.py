"""Frame sources: `realsense` (a D435i through pyrealsense2, live or a recording: the only module that
imports pyrealsense2, and only when it is chosen), `synthetic` (the simulated camera's RgbdFrames over
Zenoh); `settings` holds the RealSense source's settings, importable without pyrealsense2."""
