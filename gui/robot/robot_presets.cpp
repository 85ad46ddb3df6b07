#include "robot/robot_presets.h"

#include <cctype>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/manifolds/coordinates.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace nss::gui {

QString robotsDirectory()
{
    const QString env = qEnvironmentVariable("NSS_ROBOTS_DIR");
    if (!env.isEmpty()) return env;
    const QString installed = QCoreApplication::applicationDirPath() + QStringLiteral("/../share/nullspace-studio/robots");
    if (QFileInfo::exists(installed + QStringLiteral("/ur5/ur5.urdf"))) return QDir::cleanPath(installed);
    return QStringLiteral(NSS_SOURCE_ROBOTS);
}

std::vector<RobotPreset> robotPresets()
{
    const QString dir = robotsDirectory();
    // A fixed object standing upright (its y, Motive's up, along the robot's z) in front of the robot.
    const Mat3 upright = rotAxis(Vec3::UnitX(), M_PI / 2);
    // The iCub's palm frame: the demonstrator's hand frame turned half a turn about its x.
    const Pose palm{rotAxis(Vec3::UnitX(), M_PI), Vec3::Zero()};
    return {
        {QStringLiteral("ur5"), QCoreApplication::translate("Robot", "UR5 arm"), dir + QStringLiteral("/ur5/ur5.urdf"),
         "base", "tool0", Pose{}, Pose{upright, Vec3(-0.45, -0.1, 0.07)}, {}},
        {QStringLiteral("icub-left-arm"), QCoreApplication::translate("Robot", "iCub left arm"),
         dir + QStringLiteral("/icub/icub_upper_body.urdf"), "torso_yaw_link", "l_hand_dh_frame", palm,
         Pose{upright, Vec3(-0.3, -0.1, 0.1)}, {}},
        {QStringLiteral("icub-left-arm-torso"), QCoreApplication::translate("Robot", "iCub left arm and torso"),
         dir + QStringLiteral("/icub/icub_upper_body.urdf"), "root_link", "l_hand_dh_frame", palm,
         Pose{upright, Vec3(-0.3, -0.1, 0.1)}, {}},
    };
}

int toolLikeness(const std::string& link)
{
    std::vector<std::string> words;
    std::string word;
    for (char c : link + "_") {
        if (std::isalpha(static_cast<unsigned char>(c))) {
            word += char(std::tolower(static_cast<unsigned char>(c)));
        } else if (!word.empty()) {
            words.push_back(word);
            word.clear();
        }
    }
    auto any = [&](std::initializer_list<const char*> names) {
        for (const auto& w : words)
            for (const char* n : names)
                if (w == n) return true;
        return false;
    };
    if (any({"skin", "imu", "sensor", "ft", "camera", "eye", "eyes", "foot", "sole", "leg", "laser", "lidar", "taxel",
             "gaze", "head", "neck", "chest", "torso", "base", "knee", "ankle", "hip"}))
        return 2;
    if (any({"thumb", "index", "middle", "ring", "little", "pinky", "finger", "knuckle", "phalanx"})) return 1;
    if (any({"tool", "tcp", "ee", "eef", "effector", "flange", "gripper", "hand", "palm", "grasp", "wrist"})) return 0;
    return 1;
}

std::vector<std::string> tipCandidates(const RobotModel& model)
{
    // Movable joints from the root down to each link.
    std::vector<std::pair<int, std::string>> leaves;
    for (size_t l = 0; l < model.links.size(); ++l) {
        bool parent = false;
        for (const auto& j : model.joints) parent = parent || j.parentLink == int(l);
        if (parent) continue;
        int movable = 0;
        for (int j = model.links[l].parentJoint; j >= 0; j = model.links[size_t(model.joints[size_t(j)].parentLink)].parentJoint)
            movable += model.joints[size_t(j)].type != JointType::Fixed && !model.joints[size_t(j)].mimic;
        if (movable > 0) leaves.push_back({movable, model.links[l].name});
    }
    std::stable_sort(leaves.begin(), leaves.end(), [](const auto& a, const auto& b) {
        const int ta = toolLikeness(a.second), tb = toolLikeness(b.second);
        return ta != tb ? ta < tb : a.first > b.first;
    });
    std::vector<std::string> out;
    for (const auto& [n, name] : leaves) out.push_back(name);
    return out;
}

RobotPreset presetFromUrdf(const QString& path, const RobotModel& model, const std::string& tip)
{
    const std::vector<std::string> tips = tipCandidates(model);
    if (tips.empty()) throw std::invalid_argument(path.toStdString() + ": the robot has no movable joints to solve for");
    RobotPreset p;
    p.id = QStringLiteral("urdf:") + path;
    p.label = QFileInfo(path).fileName();
    p.urdf = path;
    p.base = model.links[size_t(model.root)].name;
    p.tip = tip.empty() ? tips.front() : tip;
    const KinematicChain chain = makeChain(model, p.base, p.tip);
    // Where the tip reaches at mid range: the median distance of random configurations' tips.
    Rng rng(3);
    std::vector<Vec3> reach;
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    for (int i = 0; i < 400; ++i) {
        Eigen::VectorXd q(chain.dof());
        for (int k = 0; k < chain.dof(); ++k) {
            const double a = std::isfinite(lo[k]) ? lo[k] : -M_PI, b = std::isfinite(hi[k]) ? hi[k] : M_PI;
            q[k] = std::uniform_real_distribution<double>(a, b)(rng);
        }
        reach.push_back(forwardKinematics(chain, q).t);
    }
    // In front of the robot (the way its tip points at mid range), not far above or below its base: where
    // an object on a table would be; of those, the one at the median distance.
    Vec3 front = forwardKinematics(chain, chain.midpoint()).t;
    front.z() = 0;
    front = front.norm() > 1e-6 ? Vec3(front.normalized()) : Vec3::UnitX();
    std::vector<Vec3> ahead;
    for (const Vec3& r : reach) {
        const Vec3 flat(r.x(), r.y(), 0);
        if (flat.norm() > 1e-6 && flat.normalized().dot(front) > std::cos(M_PI / 4) && std::abs(r.z()) < 0.5 * r.norm())
            ahead.push_back(r);
    }
    std::vector<Vec3>& pick = ahead.size() >= 20 ? ahead : reach;
    std::sort(pick.begin(), pick.end(), [](const Vec3& a, const Vec3& b) { return a.norm() < b.norm(); });
    p.fixedInRoot = Pose{rotAxis(Vec3::UnitX(), M_PI / 2), pick[pick.size() / 2]};
    return p;
}

} // namespace nss::gui
