// A dense, row-major, owning image (no padding). Views from outside come through capi/ and io/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace srp {

template <class T>
struct Image {
  int width = 0, height = 0;
  std::vector<T> pixels;

  Image() = default;
  Image(int w, int h, T fill = T()) : width(w), height(h), pixels(size_t(w) * size_t(h), fill) {}

  T& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  const T& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  T* data() { return pixels.data(); }
  const T* data() const { return pixels.data(); }
  size_t size() const { return pixels.size(); }
  bool empty() const { return pixels.empty(); }
};

using DepthImage = Image<float>;    // metres along the optical axis; 0 = no depth
using LabelImage = Image<int32_t>;  // instance index; -1 = nothing

}  // namespace srp
