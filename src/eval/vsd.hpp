// BOP's Visible Surface Discrepancy (Hodaň et al. 2016/2018, the BOP19 variant): compares the
// visible parts of the estimated and true object surfaces, so it is symmetry-blind by design.
// Depths are turned into distances from the camera centre; visibility masks use tolerance δ
// ("bop19" mode: a model pixel is visible where it is not behind the test depth by more than δ, or
// where the test depth is missing); the error per misalignment tolerance τ is the fraction of the
// union of the two visible masks that is not within τ (1 when the union is empty).
#pragma once

#include <cstdint>

#include "core/camera.hpp"
#include "core/image.hpp"

#include <vector>

namespace srp::eval {

// test: the measured depth; estimate / truth: the object rendered alone at the two poses
// (metres, 0 = nothing). One error in [0, 1] per tau.
std::vector<double> vsd(const DepthImage& test, const DepthImage& estimate, const DepthImage& truth,
                        const Camera& camera, double delta, const std::vector<double>& taus);

}  // namespace srp::eval
