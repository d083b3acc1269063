"""The Monte Carlo's camera: a measurement model of the vision pipeline, calibrated on it.

`model` holds the model, `geometry` what the lab camera can see of a scene of boxes (ray casting);
tools/calibrate_perception.py fits the model.
"""
