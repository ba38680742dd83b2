#include "core/log.hpp"

#include <atomic>
#include <mutex>

namespace srp {
namespace {

struct LogSink {
  std::mutex mutex;
  srp_log_fn fn = nullptr;
  void* user = nullptr;
  std::atomic<int> min_level{SRP_LOG_OFF};
};

LogSink& sink() {
  static LogSink instance;
  return instance;
}

}  // namespace

void set_log_sink(srp_log_fn fn, void* user, srp_log_level min_level) {
  LogSink& s = sink();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.fn = fn;
  s.user = user;
  s.min_level.store(fn ? min_level : SRP_LOG_OFF);
}

bool log_enabled(srp_log_level level) { return level >= sink().min_level.load(std::memory_order_relaxed); }

void log(srp_log_level level, const std::string& message) {
  if (!log_enabled(level)) return;
  LogSink& s = sink();
  // The lock serialises callbacks, so a callback that is not itself thread-safe still sees one
  // message at a time; it also keeps fn/user consistent while srp_set_log_callback runs.
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.fn && level >= s.min_level.load()) s.fn(level, message.c_str(), s.user);
}

}  // namespace srp
