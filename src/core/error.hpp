// Internal error type: every failure below the C boundary is an srp::Error carrying a status family
// and a message that names the argument, file or field. capi/ turns it into srp_last_error().
#pragma once

#include <srp/srp.h>

#include <stdexcept>
#include <string>

namespace srp {

class Error : public std::runtime_error {
 public:
  Error(srp_status code, const std::string& message) : std::runtime_error(message), code_(code) {}
  srp_status code() const noexcept { return code_; }

 private:
  srp_status code_;
};

[[noreturn]] inline void fail(srp_status code, const std::string& message) { throw Error(code, message); }

}  // namespace srp
