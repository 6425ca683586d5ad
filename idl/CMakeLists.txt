# Topic types: generated from the IDL files by fastddsgen at build time (never committed).
# -typeros2 gives ROS 2 style registered type names (swarm::msg::dds_::RobotPose_), so ROS 2 tools
# can read the topics; -typeobject generates TypeObjects so that tools (swarm-monitor,
# swarm-recorder) can build DynamicTypes and handle every type generically.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(idl_names Common Pose Rssi Iteration Robot Swarm Belief Run Replay Foxglove)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen/swarm/msg)
set(idl_files "")
set(gen_sources "")
foreach(name ${idl_names})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  foreach(suffix "" PubSubTypes TypeObject)
    list(APPEND gen_sources ${gen_dir}/${name}${suffix}.cxx)
  endforeach()
endforeach()

string(REPLACE ";" "," idl_names_csv "${idl_names}")
add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -typeros2 -typeobject -replace -d ${gen_dir}
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_files} > ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen.log
  COMMAND ${CMAKE_COMMAND} -DGEN_DIR=${gen_dir} -DNAMES=${idl_names_csv}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/strip_constructor_registration.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/strip_constructor_registration.cmake
  COMMENT "fastddsgen: generating topic types from idl/*.idl"
  VERBATIM)

add_library(swarm_idl STATIC ${gen_sources} register_types.cpp)
target_include_directories(swarm_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen
  ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_idl PUBLIC fastrtps fastcdr)
# Generated code is not ours to lint: no -Werror style flags, and silence its known warnings.
target_compile_options(swarm_idl PRIVATE -w)

# The IDL text of every file, embedded at build time (never committed), so that tools of the field
# (Foxglove's omgidl decoder, MCAP readers) receive each topic's schema from the running system or
# the recording itself: swarm::dds::idl_schema() (libs/dds) assembles a self-contained schema.
set(idl_text_cpp ${CMAKE_CURRENT_BINARY_DIR}/gen/idl_texts.cpp)
add_custom_command(
  OUTPUT ${idl_text_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${idl_text_cpp} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DNAMES=${idl_names_csv} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl_texts.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl_texts.cmake
  COMMENT "embedding idl/*.idl texts"
  VERBATIM)
target_sources(swarm_idl PRIVATE ${idl_text_cpp})
