// libFuzzer target: URDF loading (urdfdom underneath) and building chains from what it returns.
#include "fuzz_input.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = nss::fuzz::writeInput(data, size, ".urdf");
    return nss::fuzz::expectOnlyOurErrors([&] {
        nss::RobotModel m = nss::loadUrdf(path);
        if (m.links.size() < 2) return;
        try {
            nss::KinematicChain c = nss::makeChain(m, m.links.front().name, m.links.back().name);
            (void)nss::forwardKinematics(c, c.midpoint());
        } catch (const std::invalid_argument&) {
            // no chain between those links: a documented answer
        }
    });
}
