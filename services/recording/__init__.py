"""Recordings of the bus and the lab's Foxglove 3-D scene: the recorder, replay and the live viewer.

- `record`: `marvin record`, every bus message (and the scene) into MCAP; `McapRecorder` is also the
  campaign's recorder.
- `replay`: `marvin replay`, a recording put back onto a bus on the bus clock; `read_recording` reads one.
- `view`: `marvin view`, the same messages and scene served live over Foxglove's WebSocket protocol.
- `foxglove_scene`: `SceneBuilder`, bus messages in, Foxglove scene messages out (no I/O, no clock): what
  both the recorder and the viewer show.

Needs the `lab-tools` extra (mcap, foxglove-sdk, OpenCV); the ROS 2 bag export is `services.ros2.bag`.
"""
