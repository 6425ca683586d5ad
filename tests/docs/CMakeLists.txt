# The docs against the programs and the tree: every option README.md and docs/*.md show for a
# program is in that program's --help, every path they name exists (tests/docs/docs_test.cpp).
swarm_add_unit_test(test_docs SOURCES docs_test.cpp)
