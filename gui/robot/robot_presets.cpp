#include "robot/robot_presets.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <cmath>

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
         "base", "tool0", Pose{}, Pose{upright, Vec3(-0.45, -0.1, 0.07)}},
        {QStringLiteral("icub-left-arm"), QCoreApplication::translate("Robot", "iCub left arm"),
         dir + QStringLiteral("/icub/icub_upper_body.urdf"), "torso_yaw_link", "l_hand_dh_frame", palm,
         Pose{upright, Vec3(-0.3, -0.1, 0.1)}},
        {QStringLiteral("icub-left-arm-torso"), QCoreApplication::translate("Robot", "iCub left arm and torso"),
         dir + QStringLiteral("/icub/icub_upper_body.urdf"), "root_link", "l_hand_dh_frame", palm,
         Pose{upright, Vec3(-0.3, -0.1, 0.1)}},
    };
}

} // namespace nss::gui
