"""MARVIN-Z's bus in ROS 2's standard message types: one converter (`convert`), a bag exporter (`bag`,
`marvin export ros2bag`) and a live bridge onto rmw_zenoh's key space (`bridge`, `marvin ros2-bridge`).

Needs the `ros2` extra (rosbags); nothing here needs a ROS 2 installation."""
