// Process-wide log sink. The library never prints: messages go to the callback set through
// srp_set_log_callback(), or nowhere.
#pragma once

#include <srp/srp.h>

#include <string>

namespace srp {

void set_log_sink(srp_log_fn fn, void* user, srp_log_level min_level);
bool log_enabled(srp_log_level level);
void log(srp_log_level level, const std::string& message);

}  // namespace srp
