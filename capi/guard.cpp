#include "capi/guard.hpp"

namespace srp::capi {
namespace {
thread_local std::string t_last_error;
}

void set_last_error(const std::string& message) noexcept {
  try {
    t_last_error = message;
  } catch (...) {
    t_last_error.clear();  // out of memory while copying the message: keep "" rather than throw
  }
}

void clear_last_error() noexcept { t_last_error.clear(); }
const char* last_error() noexcept { return t_last_error.c_str(); }

void copy_out_string(const std::string& text, char* buf, size_t capacity, size_t* needed, const char* what) {
  const size_t size = text.size() + 1;
  if (needed) *needed = size;
  if (capacity > 0) require_not_null(buf, "buf");
  if (capacity < size)
    fail(SRP_E_BUFFER_TOO_SMALL, std::string(what) + " needs " + std::to_string(size) + " bytes, capacity is " +
                                     std::to_string(capacity));
  std::memcpy(buf, text.c_str(), size);
}

}  // namespace srp::capi
