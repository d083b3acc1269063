# The vision board: the RealSense D435i on USB and the detector.
#
#   docker compose -f deploy/compose/vision.yaml --env-file deploy/boards.env up -d
#
# deploy/boards.env.example lists every variable; the required ones have no default, since the
# simulator's values would be wrong here without a word.
name: marvin-z-vision

services:
  vision:
    extends: {file: base.yaml, service: vision}
    environment:
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT:?set ROUTER_ENDPOINT to both router boards, e.g. tls/10.0.0.10:7447,tls/10.0.0.11:7447}
      # The secure profile unless the lab opts out (INSECURE_BUS_REASON, boards.env): then this file is
      # ignored, the bus is plain TCP and the service logs a warning with the reason at every start.
      MARVIN_ZENOH_CONFIG: /etc/marvin/zenoh/vision.json5
      MARVIN_ZENOH_INSECURE_REASON: ${INSECURE_BUS_REASON:-}
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      MARVIN_SOURCE: ${VISION_SOURCE:-realsense}
      # Camera -> APF (4x4, row-major), measured in the lab (docs/lab.md).
      MARVIN_EXTRINSICS_MATRIX: ${CAMERA_EXTRINSICS:?set CAMERA_EXTRINSICS to the measured camera -> APF 4x4 matrix, row-major}
