"""The synthetic RGB-D camera of the simulated lab: renderer, D435i depth model, Zenoh front-end.

`geometry` (pose and pinhole projection), `render` (a z-buffer renderer for boxes), `materials` (foil, solar
cells, paint), `depth_model` (D435i-like depth errors), `optics` (glints, blur, glare, noise), `rig` (all
of them over the lab's scene), `frontend` (SyntheticCamera on the bus), `frame_io` (frames <-> images),
`cli` (`marvin sim camera`) and `spin_detections` (what the optics do to the real detector, measured).

from sim.camera.frontend import SyntheticCamera      # the lab's camera device
from sim.camera.geometry import recommended_pose     # the campaign camera pose
from sim.camera.frame_io import write_frame_png      # frames -> PNG for `marvin vision detect`
"""
