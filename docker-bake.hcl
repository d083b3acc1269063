# Every service image, for the lab's x86_64 machines and its arm64 boards (Raspberry Pi):
#
#   docker buildx create --use --name marvin       # once: the default driver cannot build multi-platform
#   docker buildx bake --push                       # every image, both platforms, tagged VERSION
#   docker buildx bake apf                          # one image (the target names are compose's services)
#   VERSION=0.2.0 REGISTRY=registry.lab:5000 docker buildx bake --push
#
# Each target is one Dockerfile build with its own EXTRA; tests/deploy/test_wheels.py reads the targets
# below and checks each image's requirements resolve to binary wheels on both platforms, and that VERSION's
# default is pyproject.toml's version.

variable "REGISTRY" {
  default = "ghcr.io/orion-lab"
}

variable "VERSION" {
  default = "0.1.0"
}

variable "PLATFORMS" {
  default = "linux/amd64,linux/arm64"
}

function "image" {
  params = [name]
  result = "${REGISTRY}/marvin-z-${name}:${VERSION}"
}

group "default" {
  targets = ["vision", "tracker-bridge", "apf", "tello-gateway", "sim-lab", "router"]
}

target "_common" {
  context    = "."
  dockerfile = "Dockerfile"
  platforms  = split(",", PLATFORMS)
  labels = {
    "org.opencontainers.image.version" = VERSION
  }
}

target "vision" {
  inherits = ["_common"]
  args     = { EXTRA = "vision,realsense" }
  tags     = [image("vision")]
}

target "tracker-bridge" {
  inherits = ["_common"]
  args     = { EXTRA = "tracker" }
  tags     = [image("tracker-bridge")]
}

target "apf" {
  inherits = ["_common"]
  args     = { EXTRA = "apf" }
  tags     = [image("apf")]
}

target "tello-gateway" {
  inherits = ["_common"]
  args     = { EXTRA = "gateway" }
  tags     = [image("tello-gateway")]
}

# The simulated lab and campaign operator (compose's `sim` profile).
target "sim-lab" {
  inherits = ["_common"]
  args     = { EXTRA = "sim" }
  tags     = [image("sim-lab")]
}

# The Zenoh router for labs without the official image (MARVIN_ROUTER=marvin): `marvin router`, the core only.
target "router" {
  inherits = ["_common"]
  args     = { EXTRA = "router" }
  tags     = [image("router")]
}
