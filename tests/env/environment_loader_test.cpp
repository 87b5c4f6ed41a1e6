// The environment loader (src/env/environment_loader.h): built-ins first, then
// libdeco-env-<Name>.so along the search path; each failure names the environment, the library
// and, when nothing was found, every path tried.
#include "env/environment_loader.h"
#include "null_host.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace deco {
namespace {

using test::NullHost;

class Constant : public Environment {
 public:
  Constant(std::string objectName, EnvironmentHost& host) : Environment(std::move(objectName), host) {}
  Args query(const Args&) override { return {42}; }
};

const std::filesystem::path kFixtures = DECO_FIXTURE_ENV_DIR;
const std::filesystem::path kExamples = DECO_EXAMPLE_ENV_DIR;

std::string failure(const std::string& name, std::span<const std::filesystem::path> path,
                    std::span<const EnvironmentEntry> builtins = {}) {
  NullHost host;
  try {
    loadEnvironment(name, "Environment" + name, host, path, builtins);
  } catch (const EnvironmentError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loading " << name << " did not fail";
  return "";
}

TEST(EnvironmentLoader, SearchPathIsTheChosenFoldersThenDecoEnvPathThenInstallFolder) {
  const std::filesystem::path chosen[] = {"/c1", "/c2"};
  auto path = environmentSearchPath(chosen, "/a::/b:");
  ASSERT_EQ(path.size(), 5u);
  EXPECT_EQ(path[0], "/c1");
  EXPECT_EQ(path[1], "/c2");
  EXPECT_EQ(path[2], "/a");
  EXPECT_EQ(path[3], "/b");
  EXPECT_EQ(path[4], environmentInstallFolder());
  EXPECT_TRUE(environmentInstallFolder().string().ends_with("lib/opendeco/environments"));
  EXPECT_EQ(environmentSearchPath({}, nullptr).size(), 1u) << "no scriptal folder, ever";
  EXPECT_EQ(environmentLibraryName("Collision"), "libdeco-env-Collision.so");
}

TEST(EnvironmentLoader, BuiltInsComeFirstAndGetTheObjectName) {
  NullHost host;
  const EnvironmentEntry builtins[] = {{kEnvironmentAbiVersion, "Density", &makeEnvironment<Constant>}};
  std::filesystem::path folders[] = {kExamples};  // holds a Density library too
  auto loaded = loadEnvironment("Density", "EnvironmentD2", host, folders, builtins);
  EXPECT_EQ(loaded.origin, "built-in");
  EXPECT_EQ(loaded.library, nullptr);
  EXPECT_EQ(loaded.environment->objectName(), "EnvironmentD2");
  EXPECT_EQ(loaded.environment->query({}), Args{42});
}

TEST(EnvironmentLoader, LoadsALibraryTwiceAsTwoIndependentEnvironments) {
  NullHost host;
  std::filesystem::path folders[] = {"/nonexistent", kExamples};
  auto a = loadEnvironment("Density", "EnvironmentDensity", host, folders, {});
  auto b = loadEnvironment("Density", "EnvironmentDensity2", host, folders, {});
  EXPECT_EQ(a.origin, (kExamples / "libdeco-env-Density.so").string());
  ASSERT_TRUE(a.library && b.library);
  a.environment->line({0.2, 0.2, 0}, {0.4, 0.4, 0});
  auto count = [](Environment& env) { return env.query({}); };
  EXPECT_EQ(count(*a.environment), (Args{"cells", 1, "primitives", 1}));
  EXPECT_EQ(count(*b.environment), (Args{"cells", 0, "primitives", 0}));
  a.environment.reset();  // then its handle: the library stays loaded for b
  a.library.reset();
  b.environment->point({0, 0, 0});
  EXPECT_EQ(count(*b.environment), (Args{"cells", 1, "primitives", 1}));
}

TEST(EnvironmentLoader, AnUnknownNameListsEveryPathTried) {
  std::filesystem::path folders[] = {"/first/folder", "/second/folder"};
  std::string message = failure("Nowhere", folders);
  EXPECT_NE(message.find("unknown environment Nowhere"), std::string::npos) << message;
  EXPECT_NE(message.find("/first/folder/libdeco-env-Nowhere.so"), std::string::npos) << message;
  EXPECT_NE(message.find("/second/folder/libdeco-env-Nowhere.so"), std::string::npos) << message;
}

TEST(EnvironmentLoader, RejectsNamesThatAreNoIdentifiers) {
  std::filesystem::path folders[] = {kFixtures};
  EXPECT_NE(failure("../Echo", folders).find("is not an environment name"), std::string::npos);
  EXPECT_NE(failure("", folders).find("is not an environment name"), std::string::npos);
}

TEST(EnvironmentLoader, NamesTheLibraryOfEachFailure) {
  std::filesystem::path folders[] = {kFixtures};
  std::string lib = (kFixtures / "libdeco-env-").string();
  std::string abi = failure("WrongAbi", folders);
  EXPECT_NE(abi.find(lib + "WrongAbi.so was built for environment ABI " + std::to_string(kEnvironmentAbiVersion + 1)),
            std::string::npos)
      << abi;
  std::string entry = failure("NoEntry", folders);
  EXPECT_NE(entry.find(lib + "NoEntry.so has no deco_environment_entry function"), std::string::npos) << entry;
  std::string thrown = failure("Throws", folders);
  EXPECT_NE(thrown.find("environment Throws (" + lib + "Throws.so): creating EnvironmentThrows failed: no licence "
                        "for EnvironmentThrows"),
            std::string::npos)
      << thrown;
  std::string named = failure("WrongName", folders);
  EXPECT_NE(named.find(lib + "WrongName.so provides the environment Other, not WrongName"), std::string::npos)
      << named;
}

TEST(EnvironmentLoader, AFileThatIsNoLibraryIsNamed) {
  auto folder = std::filesystem::temp_directory_path() / ("deco-loader-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "libdeco-env-Garbage.so") << "not a shared library";
  std::filesystem::path folders[] = {folder};
  std::string message = failure("Garbage", folders);
  EXPECT_NE(message.find("environment Garbage: cannot load " + (folder / "libdeco-env-Garbage.so").string()),
            std::string::npos)
      << message;
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace deco
