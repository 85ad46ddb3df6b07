#pragma once
// Finding what a URDF refers to, as robot packages ship them: `package://NAME/...` resolved through the
// user's folders, ROS's environment and the URDF's own ancestors; real xacro content told from the
// `xmlns:xacro` declaration that every xacro-expanded file keeps; the package's SRDF beside its urdf/.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nss {

// Resolves mesh URIs of one URDF. The routes, in order: each --package-path DIR (DIR/NAME, or DIR itself
// when it is named NAME), ROS_PACKAGE_PATH (each entry, and packages below it), AMENT_PREFIX_PATH
// (PREFIX/share/NAME), then the URDF's ancestors (a folder named NAME, or whose package.xml names NAME;
// a sibling folder NAME). Relative and file:// URIs resolve against the URDF's folder.
class PackageResolver
{
public:
    PackageResolver(const std::string& urdfPath, std::vector<std::string> packagePaths, bool useEnvironment = true);
    // The file a URI names, or nothing, with `why` saying what was searched.
    std::optional<std::string> resolve(const std::string& uri, std::string& why) const;
    // The folder of package NAME, or nothing.
    std::optional<std::string> packageFolder(const std::string& name) const;

private:
    std::string mUrdfDir;
    std::vector<std::string> mPackagePaths, mRosPaths, mAmentPrefixes;
    mutable std::map<std::string, std::optional<std::string>> mFound;  // per package name: a URDF names few
    std::optional<std::string> search(const std::string& name) const;
};

// Throws InputError(path, line, ...) at the first real xacro content: an <xacro:...> element, ${...} or
// $(...) outside comments. The xmlns:xacro declaration alone is not xacro.
void refuseXacroContent(const std::string& path, const std::string& xml);

// MoveIt's SRDF for a URDF, where the package ships one: ../srdf/<robot>.srdf or ../config/<robot>.srdf
// beside the urdf/ folder, or <robot>.srdf beside the URDF (robot: the URDF's file name or robot name).
std::optional<std::string> findSrdf(const std::string& urdfPath, const std::string& robotName);

// The pairs of links an SRDF's <disable_collisions link1 link2/> name. Throws InputError on bad XML.
std::vector<std::pair<std::string, std::string>> readDisabledCollisions(const std::string& srdfPath);

} // namespace nss
