# Deployment files: docker-compose.yml (validated with docker-compose, no Docker engine needed).
# Debian's python3 with python3-yaml (install-deps.sh --with-extras), not whatever python3 is first
# on PATH (a pyenv one may lack PyYAML).
add_test(NAME deploy.compose
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compose_test.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
swarm_test_environment(deploy.compose)
