"""Vision service: RGB-D frames -> YOLOv5 (OpenVINO) detections -> labelled 3-D points in the APF frame."""
