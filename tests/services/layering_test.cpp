// The layout's promises, checked on the built binaries' direct dependencies (the ELF NEEDED
// entries, read with readelf) and, for Bullet, which is linked statically (third_party/bullet),
// on their symbols (read with nm): the stateless simulator worker links no database, and the
// gateway and the evolution service link no physics engine. (Debian's Fast DDS library itself
// depends on libsqlite3 for its optional persistence service, so `ldd`, which lists
// dependencies of dependencies, shows it for every DDS program.)
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "process_util.h"

namespace {

std::set<std::string> Needed(const std::string& binary) {
  const RunResult r = RunCommand("readelf -d " + BinDir() + "/" + binary);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> libs;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto open = line.find("Shared library: [");
    if (open == std::string::npos) continue;
    const auto start = open + 17;
    libs.insert(line.substr(start, line.find(']', start) - start));
  }
  return libs;
}

// Whether the binary defines a symbol whose demangled name contains `fragment`.
bool Defines(const std::string& binary, const std::string& fragment) {
  const RunResult r = RunCommand("nm --defined-only -C " + BinDir() + "/" + binary);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out.find(fragment) != std::string::npos;
}

bool Any(const std::set<std::string>& libs, const std::string& fragment) {
  for (const auto& l : libs)
    if (l.find(fragment) != std::string::npos) return true;
  return false;
}

}  // namespace

// The worker keeps no state: simulation and DDS, no SQLite.
TEST(Layering, SimulatorWorkerLinksNoDatabase) {
  const auto libs = Needed("evogait-simulator");
  ASSERT_TRUE(Any(libs, "libfastrtps")) << "readelf found no dependencies";
  ASSERT_TRUE(Defines("evogait-simulator", "btMultiBodyDynamicsWorld::")) << "nm found no Bullet";
  EXPECT_TRUE(Any(libs, "libmujoco"));
  EXPECT_FALSE(Any(libs, "sqlite"));
}

// The gateway and the evolution service run no physics.
TEST(Layering, GatewayAndEvolutionLinkNoPhysics) {
  for (const char* binary : {"evogait-gateway", "evogait-evolution"}) {
    const auto libs = Needed(binary);
    ASSERT_TRUE(Any(libs, "sqlite")) << binary << ": readelf found no dependencies";
    EXPECT_FALSE(Defines(binary, "btMultiBody")) << binary;
    EXPECT_FALSE(Any(libs, "Bullet")) << binary;
    EXPECT_FALSE(Any(libs, "mujoco")) << binary;
  }
}
