"""MARVIN-Z's bus in ROS 2's standard message types: one converter (`convert`), a bag exporter (`bag`,
`marvin export ros2bag`) and a live bridge onto rmw_zenoh's key space (`bridge`, `marvin ros2-bridge`),
whose wire format is `rmw_zenoh`'s; `rihs` computes the RIHS01 type hashes and `typestore` holds the message
definitions. The ROS side's setup is docs/ros2.md.

Minimum versions on the ROS side: ROS 2 Jazzy with rmw_zenoh_cpp 0.2.4 (the first binary sync carrying
it is 0.2.5), any Kilted release (0.6.0 on), Rolling from 0.6.0. Those read the positional attachment
(sequence number, timestamp, GID) the bridge writes; Jazzy's 0.2.0-0.2.3 read named fields and refuse
it. The key expressions (`<domain>/<topic>/<DDS type>/<RIHS01 hash>`) and the liveliness token layout
(`@ros2_lv/<domain>/<zid>/<node>/<entity>/<kind>/<enclave>/<namespace>/<node name>/...`) are those of
every rmw_zenoh release since 0.2.0; the QoS in the tokens gives every field, which every release reads
alike. RIHS01 type hashes need Jazzy or later (Humble has none). Exported bags are rosbag2 version 9
(Jazzy's `ros2 bag` and later) with MCAP storage.

Needs the `ros2` extra (rosbags, xxhash); nothing here needs a ROS 2 installation."""
