// Versions, statuses, errors, logging.
#include "capi/guard.hpp"
#include "core/log.hpp"

using srp::capi::guarded;

extern "C" {

SRP_API uint32_t srp_version(void) { return SRP_VERSION_NUMBER; }

SRP_API const char* srp_version_string(void) {
#define SRP_STR2(x) #x
#define SRP_STR(x) SRP_STR2(x)
  return SRP_STR(SRP_VERSION_MAJOR) "." SRP_STR(SRP_VERSION_MINOR) "." SRP_STR(SRP_VERSION_PATCH);
#undef SRP_STR
#undef SRP_STR2
}

SRP_API const char* srp_status_str(srp_status status) {
  switch (status) {
    case SRP_OK: return "SRP_OK: success";
    case SRP_E_INVALID_ARG: return "SRP_E_INVALID_ARG: invalid argument";
    case SRP_E_NOT_FOUND: return "SRP_E_NOT_FOUND: not found";
    case SRP_E_IO: return "SRP_E_IO: input/output error";
    case SRP_E_FORMAT: return "SRP_E_FORMAT: malformed input";
    case SRP_E_BUFFER_TOO_SMALL: return "SRP_E_BUFFER_TOO_SMALL: buffer too small";
    case SRP_E_NO_SOLUTION: return "SRP_E_NO_SOLUTION: no solution";
    case SRP_E_TIMEOUT: return "SRP_E_TIMEOUT: time budget exceeded";
    case SRP_E_CANCELLED: return "SRP_E_CANCELLED: cancelled";
    case SRP_E_BACKEND: return "SRP_E_BACKEND: backend failure";
    case SRP_E_INTERNAL: return "SRP_E_INTERNAL: internal error";
    default: return "SRP_E_UNKNOWN: unknown status code";
  }
}

SRP_API const char* srp_last_error(void) { return srp::capi::last_error(); }
SRP_API void srp_clear_error(void) { srp::capi::clear_last_error(); }

SRP_API srp_status srp_set_log_callback(srp_log_fn fn, void* user, srp_log_level min_level) {
  return guarded("srp_set_log_callback", [&] {
    if (min_level < SRP_LOG_DEBUG || min_level > SRP_LOG_OFF)
      srp::fail(SRP_E_INVALID_ARG, "min_level " + std::to_string(min_level) +
                                       " is not one of SRP_LOG_DEBUG..SRP_LOG_OFF (0..4)");
    srp::set_log_sink(fn, user, min_level);
  });
}

}  // extern "C"
