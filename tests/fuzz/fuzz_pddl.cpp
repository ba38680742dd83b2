// The PDDL parser (src/task/pddl_parser.cpp). Input: domain text, a NUL byte, problem text. Without
// a NUL the whole input is tried as a domain and as a problem of the built-in domain. Accepted
// texts must survive the writer round trip (pddl_writer.hpp promises it).
#include "fuzz_common.hpp"
#include "task/default_domain.hpp"
#include "task/pddl_parser.hpp"
#include "task/pddl_writer.hpp"

#include <cstring>

template <class Fn>
static void round_trip(const char* what, Fn&& fn) {
  try {
    fn();
  } catch (const srp::Error& e) {
    std::fprintf(stderr, "%s round trip failed: %s\n", what, e.what());
    std::abort();
  }
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const void* nul = std::memchr(text, 0, size);
  const size_t split = nul ? size_t(static_cast<const char*>(nul) - text) : size;
  const std::string domain_text(text, split);
  const std::string problem_text = nul ? std::string(text + split + 1, size - split - 1) : domain_text;

  srp::fuzz::expect_only_srp_errors("parse_domain", [&] {
    const srp::task::Domain domain = nul ? srp::task::parse_domain(domain_text, "fuzz-domain.pddl")
                                         : srp::task::default_domain();
    if (nul) round_trip("domain", [&] { srp::task::parse_domain(srp::task::write_domain(domain), "again.pddl"); });
    srp::fuzz::expect_only_srp_errors("parse_problem", [&] {
      const srp::task::Problem problem = srp::task::parse_problem(problem_text, "fuzz-problem.pddl", domain);
      round_trip("problem",
                 [&] { srp::task::parse_problem(srp::task::write_problem(problem), "again.pddl", domain); });
    });
  });
  if (!nul)
    srp::fuzz::expect_only_srp_errors("parse_domain", [&] {
      const srp::task::Domain domain = srp::task::parse_domain(domain_text, "fuzz-domain.pddl");
      round_trip("domain", [&] { srp::task::parse_domain(srp::task::write_domain(domain), "again.pddl"); });
    });
  return 0;
}
