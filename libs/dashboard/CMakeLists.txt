# swarm_dashboard: the dashboard without the bus: its web page (web/, embedded into the binary at
# build time), the HTTP and WebSocket server (Boost.Beast) with its access rules, the page's and
# Foxglove's protocols, the run model the page draws and its configuration. The run model and the
# server are tested without DDS (tests/dashboard); services/dashboard feeds them from the bus.
set(web_files index.html dashboard.css dashboard.js)
set(web_sources "")
foreach(f ${web_files})
  list(APPEND web_sources ${CMAKE_CURRENT_SOURCE_DIR}/web/${f})
endforeach()
set(web_cpp ${CMAKE_CURRENT_BINARY_DIR}/gen/web_assets.cpp)
string(REPLACE ";" "," web_files_csv "${web_files}")
add_custom_command(
  OUTPUT ${web_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${web_cpp} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web
          -DFILES=${web_files_csv} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "embedding the dashboard's web page"
  VERBATIM)

add_library(swarm_dashboard STATIC src/run_model.cpp src/run_model_messages.cpp
  src/world_view.cpp src/config.cpp src/server.cpp src/http_session.cpp src/ws_session.cpp
  src/page_protocol.cpp src/access.cpp src/protocols.cpp ${web_cpp})
target_include_directories(swarm_dashboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_dashboard PUBLIC swarm_world swarm_field swarm_map swarm_idl swarm_core
  Boost::boost PRIVATE swarm_foxglove swarm_service swarm_warnings)
