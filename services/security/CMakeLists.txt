# swarm-security is a bash script over openssl (services/security/swarm-security); the build copies
# it beside the other programs, where swarm-launch finds it to check a secured run before it starts.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/bin/swarm-security
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/swarm-security
                           ${CMAKE_BINARY_DIR}/bin/swarm-security
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarm-security
                   COMMENT "swarm-security into bin")
add_custom_target(swarm-security ALL DEPENDS ${CMAKE_BINARY_DIR}/bin/swarm-security)
