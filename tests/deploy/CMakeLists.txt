# Deployment files: docker-compose.yml (validated with docker-compose, no Docker engine needed).
add_test(NAME deploy.compose
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/compose_test.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
