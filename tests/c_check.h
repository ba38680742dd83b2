/* Assertions for the C test programs: CHECK(cond) and CHECK_FAILS(call, status, needle) count
 * passes and failures in g_passed / g_failed; each main() prints "N passed, N failed". */
#ifndef SRP_TESTS_C_CHECK_H
#define SRP_TESTS_C_CHECK_H

#include <srp/srp.h>

#include <stdio.h>
#include <string.h>

static int g_passed = 0, g_failed = 0;

#define CHECK(cond)                                                           \
  do {                                                                        \
    if (cond) {                                                               \
      ++g_passed;                                                             \
    } else {                                                                  \
      ++g_failed;                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s (last error: %s)\n", __FILE__, \
              __LINE__, #cond, srp_last_error());                             \
    }                                                                         \
  } while (0)

/* The call fails with `status` and srp_last_error() mentions `needle`. */
#define CHECK_FAILS(call, status, needle)                                           \
  do {                                                                              \
    srp_status s_ = (call);                                                         \
    if (s_ == (status) && strstr(srp_last_error(), (needle)) != NULL) {             \
      ++g_passed;                                                                   \
    } else {                                                                        \
      ++g_failed;                                                                   \
      fprintf(stderr, "%s:%d: %s returned %d (%s), message '%s', wanted %d '%s'\n", \
              __FILE__, __LINE__, #call, (int)s_, srp_status_str(s_),               \
              srp_last_error(), (int)(status), (needle));                           \
    }                                                                               \
  } while (0)

#endif
