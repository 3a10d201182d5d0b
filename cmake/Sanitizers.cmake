# AVCOSIM_SANITIZE: every target built with AddressSanitizer and UndefinedBehaviorSanitizer, each
# finding fatal (so a test that triggers one fails), at -O1 with line tables (what ASan advises:
# readable reports, affordable speed) and with assertions on. With Clang the objects also carry
# libFuzzer's coverage instrumentation, so that the same build links the fuzz targets of
# tests/fuzz (AVCOSIM_FUZZ). scripts/test.sh --sanitize configures such a build.
option(AVCOSIM_SANITIZE "Build with -fsanitize=address,undefined (and libFuzzer coverage with Clang)" OFF)
set(AVCOSIM_FUZZ OFF)
if(AVCOSIM_SANITIZE)
  set(_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:${_sanitizers};-O1;-fno-omit-frame-pointer>"
                      "$<$<COMPILE_LANG_AND_ID:CXX,Clang>:-gline-tables-only>"
                      "$<$<COMPILE_LANG_AND_ID:C,Clang>:-gline-tables-only>"
                      "$<$<COMPILE_LANG_AND_ID:CXX,GNU>:-g1>" "$<$<COMPILE_LANG_AND_ID:C,GNU>:-g1>")
  add_link_options(${_sanitizers})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=fuzzer-no-link>")
    set(AVCOSIM_FUZZ ON)
  endif()
endif()
