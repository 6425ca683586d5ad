// swarm-security finds the project's files from wherever its copy stands: the build writes the
// source tree into bin/swarm-security, so a build folder outside the tree (SWARM_BUILD_DIR) or a
// copy of bin/ elsewhere finds deploy/dds/loopback.xml without --base or $SWARM_SOURCE_DIR.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "support/process.hpp"

namespace {

using namespace swarm::test;

TEST(SwarmSecurity, ACopyOutsideAnyTreeFindsTheDefaultTransportProfile) {
  TempDir dir;
  ASSERT_EQ(std::system(("mkdir -p " + dir.file("bin") + " && cp " + bin("swarm-security") + " " +
                         dir.file("bin/"))
                            .c_str()),
            0);
  const std::string cmd = "env -u SWARM_SOURCE_DIR " + dir.file("bin/swarm-security") + " init " +
                          dir.file("lab") + " --days 1 > " + dir.file("out.txt") + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string out = read_file(dir.file("out.txt"));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  // The profiles are written over the source tree's loopback profile, named in the output.
  EXPECT_NE(out.find(std::string(SWARM_SOURCE_DIR) + "/deploy/dds/loopback.xml"), std::string::npos)
      << out;
  EXPECT_NE(read_file(dir.file("lab/profiles/gateway.xml")).find("127.0.0.1"), std::string::npos);
}

}  // namespace
