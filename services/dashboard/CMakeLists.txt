# swarm-dashboard: the live page of a run (HTTP + WebSocket, Boost.Beast), Foxglove on the same port.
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

add_library(swarm_dashboard_service STATIC src/run_model.cpp src/run_model_messages.cpp
  src/world_view.cpp src/config.cpp src/server.cpp src/http_session.cpp src/ws_session.cpp
  src/page_protocol.cpp src/access.cpp src/protocols.cpp src/bus.cpp src/dashboard.cpp ${web_cpp})
target_include_directories(swarm_dashboard_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_dashboard_service PUBLIC swarm_service swarm_world swarm_field swarm_map swarm_dds
  Boost::boost PRIVATE swarm_warnings)
if(TARGET swarm_foxglove)
  target_link_libraries(swarm_dashboard_service PRIVATE swarm_foxglove)
  target_compile_definitions(swarm_dashboard_service PRIVATE SWARM_DASHBOARD_FOXGLOVE=1)
endif()

add_executable(swarm-dashboard main.cpp)
target_link_libraries(swarm-dashboard PRIVATE swarm_dashboard_service swarm_warnings)
