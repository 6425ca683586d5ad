swarm_add_unit_test(test_codecs
  SOURCES vicon_datagram_test.cpp xbee_frame_test.cpp robot_protocol_test.cpp
  LIBS swarm_codecs)

# The headers shared with the robot firmware must stay inside the subset avr-g++ takes: compile
# them as C++11 with no exceptions, no RTTI and no C++ standard library headers on the path.
add_library(codecs_firmware_subset_check OBJECT firmware_subset_check.cpp)
target_include_directories(codecs_firmware_subset_check PRIVATE
  ${SWARM_SOURCE_DIR}/libs/codecs/include ${SWARM_SOURCE_DIR}/libs/devices/include)
set_target_properties(codecs_firmware_subset_check PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS ON)
target_compile_options(codecs_firmware_subset_check PRIVATE -fno-exceptions -fno-rtti -nostdinc++)
target_link_libraries(codecs_firmware_subset_check PRIVATE swarm_warnings)
add_dependencies(test_codecs codecs_firmware_subset_check)
