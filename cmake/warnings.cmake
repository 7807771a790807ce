# House warning set (docs/conventions.md §9).  -Werror only when VTC_WERROR=ON (CI).
set(VTC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes
    -Wmissing-prototypes -Wcast-qual -Wcast-align -Wwrite-strings -Wvla)
set(EMD_EXTRA_WARNINGS -Wconversion -Wdouble-promotion)
if(VTC_WERROR)
  list(APPEND VTC_WARNINGS -Werror)
endif()
