# swarm-security is a bash script over openssl (services/security/swarm-security); the build copies
# it beside the other programs, where swarm-launch finds it to check a secured run before it starts.
# The copy gets this source tree's path written in (@SWARM_SOURCE_DIR@), so that a build folder
# outside the tree (SWARM_BUILD_DIR) finds deploy/dds/loopback.xml too.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/swarm-security ${CMAKE_CURRENT_BINARY_DIR}/configured/swarm-security
               @ONLY)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/bin/swarm-security
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/configured/swarm-security
                           ${CMAKE_BINARY_DIR}/bin/swarm-security
                   DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/configured/swarm-security
                   COMMENT "swarm-security into bin")
add_custom_target(swarm-security ALL DEPENDS ${CMAKE_BINARY_DIR}/bin/swarm-security)
