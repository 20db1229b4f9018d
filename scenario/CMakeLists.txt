# autoexp::scenario — the table-setting world, knowledge, process modules, plans and the
# tablesetter worker. Each sub-folder with a CMakeLists.txt is a sub-target of its own
# (autoexp::scenario_<name>); autoexp::scenario links them all.
add_library(autoexp_scenario INTERFACE)
add_library(autoexp::scenario ALIAS autoexp_scenario)
foreach(sub knowledge world process plans tablesetter)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
    if(TARGET autoexp_scenario_${sub})
      get_target_property(kind autoexp_scenario_${sub} TYPE)
      if(NOT kind STREQUAL "EXECUTABLE")
        target_link_libraries(autoexp_scenario INTERFACE autoexp_scenario_${sub})
      endif()
    endif()
  endif()
endforeach()
