// The one C-boundary mechanism every entry point uses: argument checks that throw srp::Error, a guard
// that turns any exception into a status + thread-local message, and versioned-struct copying.
#pragma once

#include "core/error.hpp"

#include <srp/srp.h>

#include <cmath>
#include <cstring>
#include <string>

namespace srp::capi {

void set_last_error(const std::string& message) noexcept;
void clear_last_error() noexcept;
const char* last_error() noexcept;

// Runs fn() and returns SRP_OK, or the status of the exception it threw with srp_last_error() set.
// No exception crosses this function.
template <class Fn>
srp_status guarded(const char* function, Fn&& fn) noexcept {
  try {
    fn();
    return SRP_OK;
  } catch (const Error& e) {
    set_last_error(std::string(function) + ": " + e.what());
    return e.code();
  } catch (const std::bad_alloc&) {
    set_last_error(std::string(function) + ": out of memory");
    return SRP_E_INTERNAL;
  } catch (const std::exception& e) {
    set_last_error(std::string(function) + ": internal error: " + e.what());
    return SRP_E_INTERNAL;
  } catch (...) {
    set_last_error(std::string(function) + ": internal error: unknown exception");
    return SRP_E_INTERNAL;
  }
}

template <class T>
void require_not_null(const T* p, const char* name) {
  if (!p) fail(SRP_E_INVALID_ARG, std::string(name) + " is NULL");
}

inline void require_finite(double v, const std::string& name) {
  if (!std::isfinite(v)) fail(SRP_E_INVALID_ARG, name + " is not finite (" + std::to_string(v) + ")");
}

// Copies a caller's versioned struct (first field uint32_t struct_size) over `defaults`: reads
// min(struct_size, sizeof(T)) bytes. struct_size must lie in [min_size, sizeof(T)]: smaller is a
// struct from no version of the header, larger one from a newer header than this library.
template <class T>
T read_versioned(const T* in, const T& defaults, const char* name, size_t min_size = sizeof(T)) {
  if (!in) return defaults;
  const uint32_t size = in->struct_size;
  if (size < min_size || size > sizeof(T))
    fail(SRP_E_INVALID_ARG, std::string(name) + "->struct_size is " + std::to_string(size) + ", expected " +
                                std::to_string(sizeof(T)) + " (initialise it with its _init() function)");
  T out = defaults;
  std::memcpy(static_cast<void*>(&out), in, size);
  out.struct_size = uint32_t(sizeof(T));
  return out;
}

// Writes `value` into a caller's versioned out-struct, as many bytes as the caller's struct_size
// says it has (an older caller gets the fields it knows). Same size rules as read_versioned.
template <class T>
void write_versioned(T* out, const T& value, const char* name, size_t min_size = sizeof(T)) {
  require_not_null(out, name);
  const uint32_t size = out->struct_size;
  if (size < min_size || size > sizeof(T))
    fail(SRP_E_INVALID_ARG, std::string(name) + "->struct_size is " + std::to_string(size) + ", expected " +
                                std::to_string(sizeof(T)) + " (set it to sizeof before the call)");
  std::memcpy(static_cast<void*>(out), &value, size);
  out->struct_size = size;
}

}  // namespace srp::capi

#include <functional>

namespace srp::capi {
// A C progress callback as the library's progress function (fraction -> false = cancel); empty
// when fn is NULL.
inline std::function<bool(double)> progress_from_c(srp_progress_fn fn, void* user) {
  if (!fn) return {};
  return [fn, user](double fraction) {
    srp_progress p{sizeof(srp_progress), fraction};
    return fn(&p, user) == 0;
  };
}

// Copies text (with its NUL) into a caller buffer: the (buf, capacity, &needed) convention.
// SRP_E_BUFFER_TOO_SMALL when capacity is short; `what` names the result in the message.
void copy_out_string(const std::string& text, char* buf, size_t capacity, size_t* needed, const char* what);
}  // namespace srp::capi
