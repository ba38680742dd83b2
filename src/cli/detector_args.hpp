// Flags shared by `srp estimate` and `srp bench` for the built-in detectors (detector_args.cpp):
//   --detector linemod          detect with LINEMOD templates rendered from the catalog's meshes
//   --detector segment          propose objects from the frame's geometry (perceive/segment_detector.hpp)
//   --label-top-k K             segment: catalog labels kept per proposal (3)
//   --detector-cache FILE       load the templates from FILE, or build them and write FILE
//   --detector-views V          viewpoints on the sphere (30)      --detector-rolls R   in-plane rolls (8)
//   --detector-distances MIN:MAX:N  template distances in metres (0.6:1.6:3)
//   --match-threshold P         LINEMOD similarity in percent (80) --max-detections K  (10)
#pragma once

#include "cli/args.hpp"
#include "perceive/linemod_detector.hpp"
#include "perceive/segment_detector.hpp"

#include <set>
#include <string>

namespace srp::cli {

enum class DetectorKind { None, Linemod, Segment };
// What --detector says (None when absent; a usage error for anything but linemod or segment).
DetectorKind detector_kind(const Args& args);
SegmentOptions segment_options_from_args(const Args& args);
LinemodOptions linemod_options_from_args(const Args& args);
// Loads or builds the detector as --detector-cache says and prints one line about it.
LinemodDetector make_linemod_detector(const Args& args, const Catalog& catalog, const Camera& camera);

}  // namespace srp::cli
