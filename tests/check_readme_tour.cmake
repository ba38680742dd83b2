# The README's C tour (its first ```c block) compiles as strict C99 against the public headers,
# so that the README cannot drift from include/srp/*.h. -D README, INCLUDE, CC, OUT.
file(READ "${README}" text)
string(FIND "${text}" "```c\n" start)
if(start LESS 0)
  message(FATAL_ERROR "${README}: no ```c block")
endif()
math(EXPR start "${start} + 5")
string(SUBSTRING "${text}" ${start} -1 rest)
string(FIND "${rest}" "\n```" stop)
string(SUBSTRING "${rest}" 0 ${stop} code)
file(WRITE "${OUT}" "${code}\n")
execute_process(COMMAND "${CC}" -std=c99 -Wall -Wextra -pedantic -Werror -fsyntax-only "-I${INCLUDE}" "${OUT}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the README's C tour (${OUT}) does not compile against ${INCLUDE}")
endif()
