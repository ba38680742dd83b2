# One object detection, as srp_detection of the C ABI: a box in pixels ((x, y) its top-left
# corner) and either one catalog id `label` with `score` (class_ids empty) or a confidence per
# class (class_ids[k] -> class_scores[k]; the estimator takes the argmax).
float64 x
float64 y
float64 width
float64 height
int32 label
float64 score
int32[] class_ids
float64[] class_scores
