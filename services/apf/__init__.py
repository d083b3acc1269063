"""APF guidance (SPEC section 3): the paper's potential field, target model, docking and commands.

The pure core: `field` (Eq. 1-3), `model` (nodes from detections), `integrate` (go commands),
`mission` (per-chaser state machine), `guard` (the panel guard), `drift` (mocap against the drone),
`settings` (`GuidanceSettings`, what the core reads) and `guidance` (one cycle over the latest
inputs), which runs its steps in order: `health`, `target_input`, `docking`, `field_step`, `guard_step`,
`departures`, over `state`. The service shell is `services.apf.service` (`marvin-apf`).
"""

from services.apf.field import COINCIDENT_M, Gains, chaser_acceleration, field_acceleration, hill_acceleration

__all__ = ["COINCIDENT_M", "Gains", "chaser_acceleration", "field_acceleration", "hill_acceleration"]
