# swarm_codecs: pure device codecs (Vicon UDP object stream, XBee API frames, robot command
# protocol). No I/O, no exceptions in the decode paths: bytes in, a value or a reason out.
# xbee_core.hpp and robot_protocol.hpp are header-only and also compiled by avr-g++ for the
# Shield-Bot firmware (deploy/firmware/).
add_library(swarm_codecs STATIC src/vicon_datagram.cpp src/xbee_frame.cpp)
target_include_directories(swarm_codecs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_codecs PRIVATE swarm_warnings)
