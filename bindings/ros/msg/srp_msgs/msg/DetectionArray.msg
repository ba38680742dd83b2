# The detections of one camera frame; header.stamp is the frame's stamp (the perception node pairs
# them with the RGB-D frame of the same stamp).
Header header
Detection[] detections
