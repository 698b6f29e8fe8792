# src/fs: the drives A: and B: on host folders, path rules and the sandbox
# (fs.h); no BASIC, used by src/bind's file commands.
add_library(raymite_fs STATIC fs_path.c fs_host.c fs_user.c)
target_include_directories(raymite_fs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_fs PRIVATE raymite_warnings)
