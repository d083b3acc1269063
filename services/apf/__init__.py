"""APF guidance (SPEC section 3): the paper's potential field, target model, docking and commands.

The pure core: `field` (Eq. 1-3), `model` (nodes from detections), `centroid` (the target's centroid and
body box from the body detections, smoothed over frames), `fusion` (several cameras' points on one time),
`motion` (the target's attitude and rates; SO(3) helpers in `rotation`), `ports` (docking ports that turn
with the target), `final_approach` (measured moves in to the face), `integrate` (go commands), `mission`
(per-chaser state machine), `guard` (the panel guard), `drift` (mocap against the drone), `checkpoint`
(the mission a restart resumes), `settings` (`GuidanceSettings`, what the core reads) and `guidance` (one
cycle over the latest inputs), which runs its steps in order: `health`, `target_input`, `docking`,
`field_step`, `guard_step`, `departures`, over `state`. The service shell is `service` (`marvin-apf`,
`__main__`), its settings `config` (`ApfConfig`), its Figure 9 `plot`.
"""

from services.apf.field import COINCIDENT_M, Gains, chaser_acceleration, field_acceleration, hill_acceleration

__all__ = ["COINCIDENT_M", "Gains", "chaser_acceleration", "field_acceleration", "hill_acceleration"]
