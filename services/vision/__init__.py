"""Vision service: RGB-D frames -> YOLOv5 (OpenVINO) detections -> labelled 3-D points in the APF frame.

`frames` (one RGB-D frame and the FrameSource protocol) from `sources`; `detector` (the model on OpenVINO),
`postprocess` (head rows to boxes), `boxes` (a frame's detections as arrays), `governor` (how many
inferences run at once), `deproject` (librealsense's pixel <-> ray maths), `localise` (boxes and depth to
five points per detection) and `pipeline` (frame to points) in order; `calibration` (camera -> APF from
point pairs). The lab's labelling tools: `mockup` (the measured mock-up, boxes and cylinders, from TOML),
`capture` (frames and the target's pose on disk), `autolabel` (the mock-up drawn into a frame, kept where the
depth agrees), `labelled` (a capture's YOLO labels and contact sheet), their commands `lab_tools`
(`marvin capture`, `marvin label`). The service shell is `service` (`marvin-vision`, `__main__`), its
settings `config` (`VisionConfig`) and `settings` (importable without OpenCV), its command `cli`
(`marvin vision`).
"""
