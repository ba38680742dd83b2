#include "cli/data_dir.hpp"

#include "core/error.hpp"

#include <filesystem>
#include <system_error>

#ifndef SRP_DATA_FROM_BIN
#define SRP_DATA_FROM_BIN "../share/srp/data"
#endif

namespace srp::cli {

namespace fs = std::filesystem;

std::string data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bin = ec ? fs::current_path() : exe.parent_path();
  return (bin / SRP_DATA_FROM_BIN).lexically_normal().string();
}

std::string data_file(const std::string& relative, const std::string& option) {
  const fs::path p = fs::path(data_dir()) / relative;
  if (!fs::is_regular_file(p))
    fail(SRP_E_NOT_FOUND, p.string() + ": no such file (libsrp's data, installed beside the tool in share/srp/data; "
                                       "or pass " + option + ")");
  return p.string();
}

}  // namespace srp::cli
