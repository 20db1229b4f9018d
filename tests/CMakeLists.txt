# One Catch2 binary per module (scenario may have one per sub-target).
foreach(module experimenter recorder learners planner scenario)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
