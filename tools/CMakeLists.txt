# Reproducible study and demonstration programs: every tools/studies/*.cpp becomes an executable of
# the same name (built optimised; they are run by hand, by docs scripts and by CI).
file(GLOB QUATREGION_TOOL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/studies/*.cpp")
foreach(src IN LISTS QUATREGION_TOOL_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE quatregion::quatregion quatregion_dev_flags)
endforeach()
# thread_pieces and simd_levels time the batch kernels themselves, so they take the dispatched
# SIMD component where the build has one (as the CLI does).
foreach(name IN ITEMS thread_pieces simd_levels)
  target_link_libraries(${name} PRIVATE $<TARGET_NAME_IF_EXISTS:quatregion_batch>)
endforeach()
