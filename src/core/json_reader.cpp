// Reading a JSON file with messages that name it (see json_reader.hpp).
#include "core/json_reader.hpp"

#include <fstream>
#include <sstream>

namespace srp {

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(SRP_E_NOT_FOUND, path + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(SRP_E_IO, path + ": read failed");
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    fail(SRP_E_FORMAT, path + ": malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // out_of_range: a number such as 1e999 overflows a double
    fail(SRP_E_FORMAT, path + ": malformed JSON: " + e.what());
  }
}

}  // namespace srp
