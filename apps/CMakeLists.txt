set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Glue shared by the tools: common options, case -> model building, exit-code mapping.
file(GLOB app_common_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(coral_app_common STATIC ${app_common_srcs})
target_include_directories(coral_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coral_app_common PUBLIC coral_freq coral_report coral_io coral_lines Boost::program_options)
foreach(optional coral_connect coral_sim)  # modules still being written are linked once they exist
  if(TARGET ${optional})
    target_link_libraries(coral_app_common PUBLIC ${optional})
  endif()
endforeach()

file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/coral-*)
foreach(dir ${tool_dirs})
  get_filename_component(tool ${dir} NAME)
  file(GLOB tool_srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_executable(${tool} ${tool_srcs})
  target_link_libraries(${tool} PRIVATE coral_app_common)
endforeach()
