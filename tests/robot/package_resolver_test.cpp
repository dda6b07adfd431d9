// PackageResolver: the search order (package_paths, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH/share),
// packages found by directory name or package.xml name, file:// and relative paths, and the
// error for an unknown package.
#include "lesplan/robot/package_resolver.h"

#include <gtest/gtest.h>

#include "robot_test_util.h"
#include "test_util.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;
using testing::errorOf;
using testing::ScopedEnv;
using testing::TempDir;
using testing::writeFile;

std::string packageXml(const std::string& name) {
  return "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <!-- <name>not_this</name> -->\n"
         "  <name> " +
         name + " </name>\n  <version>0.0.1</version>\n</package>\n";
}

TEST(PackageResolver, SearchOrderIsPackagePathsThenRosThenAment) {
  TempDir tmp("resolver_order");
  for (const char* root : {"first", "second", "ros", "ament/share"}) {
    fs::create_directories(tmp / (std::string(root) + "/demo"));
  }
  const ScopedEnv ros("ROS_PACKAGE_PATH",
                      (tmp / "nowhere").string() + "::" + (tmp / "ros").string());
  const ScopedEnv ament("AMENT_PREFIX_PATH", (tmp / "ament").string());
  const std::string rest = "/meshes/a.stl";
  EXPECT_EQ(PackageResolver({(tmp / "first").string(), (tmp / "second").string()})
                .resolve("package://demo/meshes/a.stl", "/base"),
            (tmp / "first").string() + "/demo" + rest);
  EXPECT_EQ(PackageResolver({(tmp / "empty").string(), (tmp / "second").string()})
                .resolve("package://demo/meshes/a.stl", "/base"),
            (tmp / "second").string() + "/demo" + rest);
  EXPECT_EQ(PackageResolver().resolve("package://demo/meshes/a.stl", "/base"),
            (tmp / "ros").string() + "/demo" + rest);
  {
    const ScopedEnv noRos("ROS_PACKAGE_PATH", std::nullopt);
    EXPECT_EQ(PackageResolver().resolve("package://demo/meshes/a.stl", "/base"),
              (tmp / "ament/share").string() + "/demo" + rest);
  }
  const PackageResolver r({(tmp / "first").string()});
  const std::vector<std::string> expected = {(tmp / "first").string(), (tmp / "nowhere").string(),
                                             (tmp / "ros").string(),
                                             (tmp / "ament/share").string()};
  EXPECT_EQ(r.searchPath(), expected);
}

TEST(PackageResolver, FindsPackagesByPackageXmlName) {
  TempDir tmp("resolver_xml");
  const ScopedEnv ros("ROS_PACKAGE_PATH", std::nullopt);
  const ScopedEnv ament("AMENT_PREFIX_PATH", std::nullopt);
  writeFile(tmp / "ws/src/b_copy/package.xml", packageXml("dup"));
  writeFile(tmp / "ws/src/a_copy/package.xml", packageXml("dup"));
  writeFile(tmp / "ws/src/group/deep_dir/package.xml", packageXml("deep"));
  writeFile(tmp / "ws/src/outer/package.xml", packageXml("outer"));
  writeFile(tmp / "ws/src/outer/inner/package.xml", packageXml("inner"));
  writeFile(tmp / "ws/.hidden/secret/package.xml", packageXml("secret"));
  const PackageResolver r({(tmp / "ws").string()});
  EXPECT_EQ(r.packageDirectory("dup"), (tmp / "ws/src/a_copy").string());  // sorted order
  EXPECT_EQ(r.packageDirectory("deep"), (tmp / "ws/src/group/deep_dir").string());
  EXPECT_EQ(r.packageDirectory("outer"), (tmp / "ws/src/outer").string());
  EXPECT_NE(errorOf([&] { (void)r.packageDirectory("inner"); }), "");     // inside a package
  EXPECT_NE(errorOf([&] { (void)r.packageDirectory("secret"); }), "");    // hidden directory
  EXPECT_NE(errorOf([&] { (void)r.packageDirectory("not_this"); }), "");  // a comment
  // A search directory that is itself the package.
  EXPECT_EQ(PackageResolver({(tmp / "ws/src/outer").string()}).packageDirectory("outer"),
            (tmp / "ws/src/outer").string());
  // Cached: found again after the directory is gone.
  fs::remove_all(tmp / "ws/src/group");
  EXPECT_EQ(r.packageDirectory("deep"), (tmp / "ws/src/group/deep_dir").string());
}

TEST(PackageResolver, FileUrisAndPlainPaths) {
  const PackageResolver r({"/nonexistent"});
  EXPECT_EQ(r.resolve("file:///abs/dir/../m.stl", "/base"), "/abs/m.stl");
  EXPECT_EQ(r.resolve("file://meshes/m.stl", "/base/urdf"), "/base/urdf/meshes/m.stl");
  EXPECT_EQ(r.resolve("../meshes/m.dae", "/base/urdf"), "/base/meshes/m.dae");
  EXPECT_EQ(r.resolve("/abs/m.obj", "/base"), "/abs/m.obj");
  const std::string scheme = errorOf([&] { (void)r.resolve("http://host/m.stl", "/base"); });
  EXPECT_NE(scheme.find("unsupported URI scheme in 'http://host/m.stl'"), std::string::npos)
      << scheme;
  const std::string malformed = errorOf([&] { (void)r.resolve("package://only_name", "/b"); });
  EXPECT_NE(malformed.find("malformed URI 'package://only_name'"), std::string::npos) << malformed;
}

TEST(PackageResolver, UnknownPackageErrorNamesPackageAndDirectories) {
  TempDir tmp("resolver_missing");
  const ScopedEnv ros("ROS_PACKAGE_PATH", (tmp / "ros").string());
  const ScopedEnv ament("AMENT_PREFIX_PATH", (tmp / "prefix").string());
  const PackageResolver r({(tmp / "mine").string()});
  const std::string msg = errorOf([&] { (void)r.resolve("package://ghost_pkg/m.stl", "/b"); });
  EXPECT_NE(msg.find("package 'ghost_pkg' not found"), std::string::npos) << msg;
  for (const char* d : {"mine", "ros", "prefix/share"}) {
    EXPECT_NE(msg.find("'" + (tmp / d).string() + "'"), std::string::npos) << d << ": " << msg;
  }
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

}  // namespace
}  // namespace lesplan
