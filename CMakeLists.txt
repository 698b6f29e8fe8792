cmake_minimum_required(VERSION 3.20)
project(raymite VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2 -g")

option(RAYMITE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(RAYMITE_SANITIZE)
  # float-cast-overflow is not part of gcc's "undefined" set
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors in project code; link this into every project target.
add_library(raymite_warnings INTERFACE)
target_compile_options(raymite_warnings INTERFACE
  -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes -Wmissing-prototypes)

enable_testing()

# Data the build and the tests need lives in the repository (see README).
set(RAYMITE_DATA_DIR ${CMAKE_SOURCE_DIR}/data)

# Each folder owns its own CMakeLists.txt. RAYMITE_DIRS can narrow the set
# (e.g. -DRAYMITE_DIRS="src/engine;tests/engine") for focused work.
set(RAYMITE_ALL_DIRS src/engine src/basic src/gfx src/gui src/platform src/audio src/fs src/bind
    src/console src/cli bench tests/engine tests/basic tests/gfx tests/fs tests/files tests/bind
    tests/audio tests/e2e tests/console
    tests/fuzz tests/matrix tests/limits tests/pixels tests/commands port/picomite)
# The default is "all", so folders added later are built in an existing build
# folder too; a cache from before holds the whole list then, recognised by
# port/picomite (which no narrowed set names), and counts as "all".
set(RAYMITE_DIRS "all" CACHE STRING "Folders to build (all, or a list)")
if(RAYMITE_DIRS STREQUAL "all" OR "port/picomite" IN_LIST RAYMITE_DIRS)
  set(RAYMITE_DIRS "all" CACHE STRING "Folders to build (all, or a list)" FORCE)
  set(raymite_dirs ${RAYMITE_ALL_DIRS})
else()
  set(raymite_dirs ${RAYMITE_DIRS})
endif()
if(EMSCRIPTEN)
  # The browser build (make web, scripts/web-build): the program's
  # libraries (every src/ folder but the command line) and src/web.
  file(GLOB raymite_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_SOURCE_DIR}
       ${CMAKE_SOURCE_DIR}/src/*)
  list(REMOVE_ITEM raymite_dirs src/cli)
  set(CMAKE_C_FLAGS_RELEASE "-O2") # no DWARF in the page's wasm
  # OFF only to measure what Asyncify costs (docs/web.md): that page blocks.
  option(RAYMITE_WEB_ASYNCIFY "Suspend the interpreter with Asyncify" ON)
endif()
foreach(dir ${raymite_dirs})
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
