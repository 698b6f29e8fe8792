# tests/fs: cmocka tests of src/fs: the firmware's path rules, wildcard
# matching, and the sandbox (escape attempts on real temporary folders).
find_library(CMOCKA_LIB cmocka REQUIRED)
foreach(t test_fs_path test_fs_sandbox)
  add_executable(fs_${t} ${t}.c)
  target_link_libraries(fs_${t} PRIVATE raymite_fs ${CMOCKA_LIB} raymite_warnings)
  add_test(NAME fs.${t} COMMAND fs_${t})
endforeach()
