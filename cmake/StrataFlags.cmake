# Compiler flags shared by every strata target: warnings, -ffp-contract=off (a fused
# multiply-add silently breaks the error-free transformations of the exact predicates),
# optional -Werror and sanitizers.
add_library(strata_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(strata_flags INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
  if(STRATA_WERROR)
    target_compile_options(strata_flags INTERFACE -Werror)
  endif()
  if(STRATA_SANITIZE)
    target_compile_options(strata_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=all)
    target_link_options(strata_flags INTERFACE -fsanitize=address,undefined)
  endif()
elseif(MSVC)
  target_compile_options(strata_flags INTERFACE /W4 /fp:precise)
endif()
# Flags must also reach consumers that link the static library with sanitizers on.
if(STRATA_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(STRATA_SANITIZE_LINK -fsanitize=address,undefined)
endif()
