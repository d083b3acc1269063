"""The synthetic RGB-D camera of the simulated lab: renderer, D435i depth model, Zenoh front-end.

from sim.camera.frontend import SyntheticCamera      # the lab's camera device
from sim.camera.geometry import recommended_pose     # the campaign camera pose
from sim.camera.frame_io import write_frame_png      # frames -> PNG for `marvin vision detect`
"""
