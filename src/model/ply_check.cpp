// PLY structure check (see ply_check.hpp).
#include "model/ply_check.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace srp {

namespace {

constexpr size_t kMaxHeaderBytes = 64 * 1024;

struct ScalarType {
  const char* name;
  int bytes;
  bool is_integer;
  uint64_t max_count;  // largest value a list count of this type may hold
};

const ScalarType* scalar_type(const std::string& name) {
  static const ScalarType kTypes[] = {
      {"char", 1, true, 127},           {"int8", 1, true, 127},           {"uchar", 1, true, 255},
      {"uint8", 1, true, 255},          {"short", 2, true, 32767},        {"int16", 2, true, 32767},
      {"ushort", 2, true, 65535},       {"uint16", 2, true, 65535},       {"int", 4, true, 2147483647},
      {"int32", 4, true, 2147483647},   {"uint", 4, true, 4294967295u},   {"uint32", 4, true, 4294967295u},
      {"float", 4, false, 0},           {"float32", 4, false, 0},         {"double", 8, false, 0},
      {"float64", 8, false, 0}};
  for (const ScalarType& t : kTypes)
    if (name == t.name) return &t;
  return nullptr;
}

struct Property {
  const ScalarType* type = nullptr;        // the scalar, or the list's items
  const ScalarType* count_type = nullptr;  // set for lists
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  bool has_list() const {
    for (const Property& p : properties)
      if (p.count_type) return true;
    return false;
  }
  uint64_t fixed_bytes() const {  // per instance, without lists
    uint64_t b = 0;
    for (const Property& p : properties) b += uint64_t(p.type->bytes);
    return b;
  }
};

enum class Format { ascii, binary_little_endian, binary_big_endian };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  size_t body_offset = 0;
};

bool is_count(const std::string& s) {
  if (s.empty() || s.size() > 12) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

Header parse_header(const std::string& file, const std::string& path) {
  auto bad = [&](int line_no, const std::string& why) {
    fail(SRP_E_FORMAT, path + ": PLY header line " + std::to_string(line_no) + ": " + why);
  };
  Header h;
  bool have_format = false;
  size_t pos = 0;
  for (int line_no = 1;; ++line_no) {
    const size_t nl = file.find('\n', pos);
    if (nl == std::string::npos || nl >= kMaxHeaderBytes)
      fail(SRP_E_FORMAT, path + ": PLY header has no end_header within its first " +
                             std::to_string(kMaxHeaderBytes / 1024) + " KiB");
    std::string line = file.substr(pos, nl - pos);
    pos = nl + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      if (line != "ply") bad(1, "expected 'ply'");
      continue;
    }
    const std::vector<std::string> w = words(line);
    if (w.empty()) bad(line_no, "empty line");
    const std::string& key = w[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (have_format) bad(line_no, "second format line");
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        bad(line_no, "expected 'format ascii|binary_little_endian|binary_big_endian VERSION'");
      have_format = true;
      h.format = w[1] == "ascii" ? Format::ascii
                 : w[1] == "binary_little_endian" ? Format::binary_little_endian
                                                  : Format::binary_big_endian;
    } else if (key == "element") {
      if (w.size() != 3 || !is_count(w[2])) bad(line_no, "expected 'element NAME COUNT'");
      h.elements.push_back({w[1], std::stoull(w[2]), {}});
    } else if (key == "property") {
      if (h.elements.empty()) bad(line_no, "property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        p.count_type = scalar_type(w[2]);
        p.type = scalar_type(w[3]);
        if (!p.count_type || !p.type) bad(line_no, "unknown list type in '" + line.substr(0, 80) + "'");
        if (!p.count_type->is_integer) bad(line_no, "list count type '" + w[2] + "' is not an integer type");
      } else if (w.size() == 3 && scalar_type(w[1])) {
        p.type = scalar_type(w[1]);
      } else {
        bad(line_no, "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME', got '" + line.substr(0, 80) +
                         "'");
      }
      h.elements.back().properties.push_back(p);
    } else if (key == "end_header") {
      if (w.size() != 1) bad(line_no, "text after end_header");
      break;
    } else {
      bad(line_no, "unknown keyword '" + key.substr(0, 40) + "'");
    }
  }
  if (!have_format) fail(SRP_E_FORMAT, path + ": PLY header has no format line");
  h.body_offset = pos;
  return h;
}

[[noreturn]] void body_error(const std::string& path, const Element& e, uint64_t instance, const std::string& why) {
  fail(SRP_E_FORMAT, path + ": PLY element '" + e.name.substr(0, 40) + "' instance " + std::to_string(instance) +
                         " of " + std::to_string(e.count) + ": " + why);
}

// Reads an unsigned list count of `type` at `p` (bounds checked by the caller).
uint64_t read_binary_count(const unsigned char* p, const ScalarType& type, bool big_endian, bool& negative) {
  uint64_t v = 0;
  for (int k = 0; k < type.bytes; ++k) v |= uint64_t(p[big_endian ? type.bytes - 1 - k : k]) << (8 * k);
  const bool is_signed = type.max_count < (uint64_t(1) << (8 * type.bytes)) - 1;
  negative = is_signed && (v >> (8 * type.bytes - 1)) != 0;
  return v;
}

void check_binary_body(const std::string& file, const Header& h, const std::string& path) {
  const unsigned char* data = reinterpret_cast<const unsigned char*>(file.data());
  const uint64_t end = file.size();
  uint64_t at = h.body_offset;
  const bool big = h.format == Format::binary_big_endian;
  for (const Element& e : h.elements) {
    if (!e.has_list()) {  // counts have at most 12 digits and rows at most 64 KiB: no overflow
      const uint64_t need = e.count * e.fixed_bytes();
      if (need > end - at)
        fail(SRP_E_FORMAT, path + ": PLY body ends inside element '" + e.name.substr(0, 40) + "' (" +
                               std::to_string(e.count) + " instances need " + std::to_string(need) + " bytes, " +
                               std::to_string(end - at) + " left)");
      at += need;
      continue;
    }
    for (uint64_t i = 0; i < e.count; ++i)  // every instance consumes at least one byte
      for (const Property& p : e.properties) {
        if (!p.count_type) {
          if (uint64_t(p.type->bytes) > end - at) body_error(path, e, i, "file ends inside it");
          at += uint64_t(p.type->bytes);
          continue;
        }
        if (uint64_t(p.count_type->bytes) > end - at) body_error(path, e, i, "file ends inside it");
        bool negative = false;
        const uint64_t n = read_binary_count(data + at, *p.count_type, big, negative);
        if (negative) body_error(path, e, i, "negative list count");
        at += uint64_t(p.count_type->bytes);
        if (n > (end - at) / uint64_t(p.type->bytes))
          body_error(path, e, i, "list of " + std::to_string(n) + " runs past the end of the file");
        at += n * uint64_t(p.type->bytes);
      }
  }
}

// Whitespace-separated tokens of the ASCII body.
struct Tokens {
  const std::string& text;
  size_t at;
  bool next(size_t& begin, size_t& length) {
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
    if (at >= text.size()) return false;
    begin = at;
    while (at < text.size() && !std::isspace(static_cast<unsigned char>(text[at]))) ++at;
    length = at - begin;
    return true;
  }
};

void check_ascii_body(const std::string& file, const Header& h, const std::string& path) {
  Tokens tokens{file, h.body_offset};
  size_t begin = 0, length = 0;
  for (const Element& e : h.elements) {
    if (e.properties.empty()) continue;
    for (uint64_t i = 0; i < e.count; ++i)  // every instance consumes at least one token
      for (const Property& p : e.properties) {
        if (!tokens.next(begin, length)) body_error(path, e, i, "file ends inside it");
        if (!p.count_type) continue;
        uint64_t n = 0;
        bool integer = length <= 10;
        for (size_t k = 0; k < length && integer; ++k) {
          const char c = file[begin + k];
          integer = c >= '0' && c <= '9';
          n = n * 10 + uint64_t(c - '0');
        }
        if (!integer || n > p.count_type->max_count)
          body_error(path, e, i, "list count '" + file.substr(begin, std::min<size_t>(length, 24)) +
                                     "' is not an integer within " + p.count_type->name);
        for (uint64_t k = 0; k < n; ++k)
          if (!tokens.next(begin, length)) body_error(path, e, i, "file ends inside its list");
      }
  }
}

}  // namespace

bool looks_like_ply(const std::string& path) {
  // Assimp hands a file to its PLY reader by extension, or by signature when the extension is
  // not one it knows; both are caught here.
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : std::string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ply") return true;
  std::ifstream f(path, std::ios::binary);
  char magic[3] = {};
  f.read(magic, 3);
  return f.gcount() == 3 && std::tolower(magic[0]) == 'p' && std::tolower(magic[1]) == 'l' &&
         std::tolower(magic[2]) == 'y';
}

void check_ply_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(SRP_E_IO, path + ": cannot open");
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  if (size < 0) fail(SRP_E_IO, path + ": cannot read");
  std::string file(size_t(size), '\0');
  f.seekg(0);
  f.read(&file[0], size);
  if (f.gcount() != size) fail(SRP_E_IO, path + ": read failed");
  const Header h = parse_header(file, path);
  if (h.format == Format::ascii)
    check_ascii_body(file, h, path);
  else
    check_binary_body(file, h, path);
}

}  // namespace srp
