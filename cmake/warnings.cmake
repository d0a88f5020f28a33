# One place for compiler flags. Every aquapool target links aquapool_warnings.
add_library(aquapool_warnings INTERFACE)
target_compile_options(aquapool_warnings INTERFACE
  -Wall -Wextra -Wpedantic
  -Wshadow              # a shadowed member is a classic source of wrong-state bugs
  -Wconversion -Wsign-conversion  # wire formats: every narrowing must be explicit
  -Wold-style-cast
  -Wnon-virtual-dtor
  -Woverloaded-virtual
  -Wimplicit-fallthrough
  # Not -Wnull-dereference: GCC 12 reports false positives inside CLI11's inlined helpers.
)
if(AQUAPOOL_WERROR)
  target_compile_options(aquapool_warnings INTERFACE -Werror)
endif()

if(AQUAPOOL_SANITIZER)
  add_compile_options(-fsanitize=${AQUAPOOL_SANITIZER} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${AQUAPOOL_SANITIZER})
endif()
