# Scenario tests: one binary per scenario sub-target, each in its own sub-folder.
foreach(sub knowledge world process plans tablesetter)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
