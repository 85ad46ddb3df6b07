// Package URIs, xacro content and SRDFs (tinyxml2 for the XML; urdfdom is not needed to find files).
#include "nullspace_studio/kinematics/robot_files.h"

#include "nullspace_studio/error.h"

#include <tinyxml2.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace nss {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitPathList(const char* value)
{
    std::vector<std::string> out;
    if (!value) return out;
    std::stringstream ss(value);
    std::string item;
    while (std::getline(ss, item, ':'))
        if (!item.empty()) out.push_back(item);
    return out;
}

bool isDir(const fs::path& p)
{
    std::error_code ec;
    return fs::is_directory(p, ec);
}

// The <name> of a package.xml in `dir`, or "".
std::string packageXmlName(const fs::path& dir)
{
    const fs::path manifest = dir / "package.xml";
    std::error_code ec;
    if (!fs::is_regular_file(manifest, ec)) return "";
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(manifest.string().c_str()) != tinyxml2::XML_SUCCESS) return "";
    const tinyxml2::XMLElement* root = doc.FirstChildElement("package");
    const tinyxml2::XMLElement* name = root ? root->FirstChildElement("name") : nullptr;
    return name && name->GetText() ? name->GetText() : "";
}

bool isPackage(const fs::path& dir, const std::string& name)
{
    return dir.filename() == name || packageXmlName(dir) == name;
}

// A package named `name` at or below `dir` (ROS 1 crawls ROS_PACKAGE_PATH entries for package.xml);
// bounded so that a path entry of "/" cannot walk the disk.
std::optional<fs::path> findBelow(const fs::path& dir, const std::string& name, int depth)
{
    if (!isDir(dir)) return std::nullopt;
    if (isPackage(dir, name)) return dir;
    if (depth == 0) return std::nullopt;
    if (isDir(dir / name)) return dir / name;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, fs::directory_options::skip_permission_denied, ec)) {
        if (!entry.is_directory(ec) || entry.path().filename().string().rfind('.', 0) == 0) continue;
        if (auto found = findBelow(entry.path(), name, depth - 1)) return found;
    }
    return std::nullopt;
}

} // namespace

PackageResolver::PackageResolver(const std::string& urdfPath, std::vector<std::string> packagePaths, bool useEnvironment)
    : mUrdfDir(fs::absolute(fs::path(urdfPath)).parent_path().string()), mPackagePaths(std::move(packagePaths))
{
    if (!useEnvironment) return;
    mRosPaths = splitPathList(std::getenv("ROS_PACKAGE_PATH"));
    mAmentPrefixes = splitPathList(std::getenv("AMENT_PREFIX_PATH"));
}

std::optional<std::string> PackageResolver::packageFolder(const std::string& name) const
{
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) return std::nullopt;
    auto it = mFound.find(name);
    if (it == mFound.end()) it = mFound.emplace(name, search(name)).first;
    return it->second;
}

std::optional<std::string> PackageResolver::search(const std::string& name) const
{
    for (const auto& dir : mPackagePaths) {
        if (isDir(fs::path(dir) / name)) return (fs::path(dir) / name).string();
        if (isDir(dir) && isPackage(dir, name)) return dir;
    }
    for (const auto& dir : mRosPaths)
        if (auto found = findBelow(dir, name, 3)) return found->string();
    for (const auto& prefix : mAmentPrefixes)
        if (isDir(fs::path(prefix) / "share" / name)) return (fs::path(prefix) / "share" / name).string();
    // The URDF's own ancestors: a source checkout (pkg/urdf/robot.urdf) or an installed share folder
    // (share/pkg/robots/x/model.urdf); a package beside one of them (src/pkg_a, src/pkg_b).
    for (fs::path dir = mUrdfDir; !dir.empty(); dir = dir.parent_path()) {
        if (isPackage(dir, name)) return dir.string();
        if (isDir(dir / name)) return (dir / name).string();
        if (dir == dir.parent_path()) break;
    }
    return std::nullopt;
}

std::optional<std::string> PackageResolver::resolve(const std::string& uri, std::string& why) const
{
    const std::string pkg = "package://", file = "file://";
    if (uri.rfind(pkg, 0) == 0) {
        const std::string rest = uri.substr(pkg.size());
        const size_t slash = rest.find('/');
        const std::string name = rest.substr(0, slash);
        const std::optional<std::string> folder = packageFolder(name);
        if (!folder) {
            why = "'" + uri + "' not found: no package '" + name +
                  "' under --package-path, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH or the URDF's folders";
            return std::nullopt;
        }
        const fs::path p = slash == std::string::npos ? fs::path(*folder) : fs::path(*folder) / rest.substr(slash + 1);
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) {
            why = "'" + uri + "' not found: package '" + name + "' is " + *folder + ", which has no " + p.string();
            return std::nullopt;
        }
        return p.string();
    }
    fs::path p = uri.rfind(file, 0) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
    if (p.is_relative()) p = fs::path(mUrdfDir) / p;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
        why = "'" + uri + "' does not exist (" + p.string() + ")";
        return std::nullopt;
    }
    return p.string();
}

namespace {

// "${...}" or "$(...)": how a substitution that opens with `open` reads.
std::string substitution(const char* open) { return std::string(open) + (open[1] == '{' ? "...}" : "...)"); }

// The first xacro construct in an element or below it, as (line, what).
std::optional<std::pair<int, std::string>> firstXacro(const tinyxml2::XMLNode* node)
{
    for (const tinyxml2::XMLNode* n = node->FirstChild(); n; n = n->NextSibling()) {
        if (const tinyxml2::XMLElement* e = n->ToElement()) {
            const std::string name = e->Name();
            if (name.rfind("xacro:", 0) == 0) return std::pair{e->GetLineNum(), "<" + name + "> element"};
            for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
                const std::string v = a->Value();
                for (const char* open : {"${", "$("})
                    if (v.find(open) != std::string::npos)
                        return std::pair{a->GetLineNum(), substitution(open) + " in " + name + "/@" + a->Name() + " = \"" + v + "\""};
            }
            if (auto inner = firstXacro(e)) return inner;
        } else if (const tinyxml2::XMLText* t = n->ToText()) {
            const std::string v = t->Value();
            for (const char* open : {"${", "$("})
                if (v.find(open) != std::string::npos) return std::pair{t->GetLineNum(), substitution(open) + " in the text of <" +
                                                          std::string(node->ToElement() ? node->ToElement()->Name() : "") + ">"};
        }
    }
    return std::nullopt;
}

} // namespace

void refuseXacroContent(const std::string& path, const std::string& xml)
{
    tinyxml2::XMLDocument doc;
    // Malformed XML is urdfdom's to report; only a readable document can hold xacro content.
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return;
    if (auto hit = firstXacro(&doc)) {
        throw InputError(path, hit->first, "xacro content (" + hit->second + "): expand it first (xacro FILE > robot.urdf)");
    }
}

std::optional<std::string> findSrdf(const std::string& urdfPath, const std::string& robotName)
{
    const fs::path urdf = fs::absolute(fs::path(urdfPath));
    const fs::path dir = urdf.parent_path(), up = dir.parent_path();
    std::vector<std::string> stems{urdf.stem().string()};
    if (!robotName.empty() && robotName != stems[0]) stems.push_back(robotName);
    std::error_code ec;
    for (const auto& stem : stems)
        for (const fs::path& candidate : {up / "srdf" / (stem + ".srdf"), up / "config" / (stem + ".srdf"), dir / (stem + ".srdf")})
            if (fs::is_regular_file(candidate, ec)) return candidate.string();
    return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> readDisabledCollisions(const std::string& srdfPath)
{
    tinyxml2::XMLDocument doc;
    const tinyxml2::XMLError err = doc.LoadFile(srdfPath.c_str());
    if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
        throw InputError(srdfPath, 0, "cannot open the SRDF");
    if (err != tinyxml2::XML_SUCCESS)
        throw InputError(srdfPath, doc.ErrorLineNum(), std::string("not valid XML: ") + doc.ErrorName());
    const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
    if (!robot) throw InputError(srdfPath, 1, "an SRDF needs a <robot> element");
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement("disable_collisions"); e;
         e = e->NextSiblingElement("disable_collisions")) {
        const char* a = e->Attribute("link1");
        const char* b = e->Attribute("link2");
        if (!a || !b) throw InputError(srdfPath, e->GetLineNum(), "<disable_collisions> needs link1 and link2");
        pairs.emplace_back(a, b);
    }
    return pairs;
}

} // namespace nss
