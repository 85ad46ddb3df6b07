// Benchmark (issue 4 protocol): 10,000 random joint configurations within limits -> FK -> targets; seed at
// the joint-limit midpoint; tolerance 1e-5 per position and rotation component; 5 ms timeout. Our solver
// beside Orocos KDL's ChainIkSolverPos_NR_JL on the same targets, in the same run (when KDL is built in).
#include "nullspace_studio/kinematics/ik.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#ifdef NSS_WITH_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#endif

using namespace nss;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats
{
    int solved = 0;
    std::vector<double> ms;
    void print(const char* who, int n) const
    {
        std::vector<double> s = ms;
        std::sort(s.begin(), s.end());
        double mean = 0;
        for (double v : s) mean += v;
        mean /= double(s.size());
        std::printf("  %-28s solved %6.2f%%  mean %.4f ms  median %.4f ms\n", who, 100.0 * solved / n, mean, s[s.size() / 2]);
    }
};


#ifdef NSS_WITH_KDL
KDL::Frame toKdl(const Pose& p)
{
    return KDL::Frame(KDL::Rotation(p.R(0, 0), p.R(0, 1), p.R(0, 2), p.R(1, 0), p.R(1, 1), p.R(1, 2), p.R(2, 0), p.R(2, 1), p.R(2, 2)),
                      KDL::Vector(p.t.x(), p.t.y(), p.t.z()));
}
// The same chain as KDL segments: each joint at a segment's root, the next joint's origin as its tip.
KDL::Chain toKdl(const KinematicChain& c)
{
    KDL::Chain k;
    Pose pending = c.basePrefix;
    for (int j : c.joints) {
        const RobotJoint& joint = c.model->joints[size_t(j)];
        pending = pending * joint.origin;
        if (joint.type == JointType::Fixed) continue;
        k.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), toKdl(pending)));
        const KDL::Vector axis(joint.axis.x(), joint.axis.y(), joint.axis.z());
        k.addSegment(KDL::Segment(KDL::Joint(KDL::Vector::Zero(), axis,
                                             joint.type == JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis),
                                  KDL::Frame::Identity()));
        pending = Pose{};
    }
    k.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), toKdl(pending * c.tcp)));
    return k;
}
#endif

void run(const char* name, const KinematicChain& chain, int n)
{
    std::mt19937_64 rng(11);
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper(), seed = chain.midpoint();
    std::vector<Pose> targets;
    for (int i = 0; i < n; ++i) {
        Eigen::VectorXd q(chain.dof());
        for (int k = 0; k < chain.dof(); ++k) q[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
        targets.push_back(forwardKinematics(chain, q));
    }
    std::printf("%s (%d DoF), %d targets:\n", name, chain.dof(), n);
    // Either solver's answer verified the same way: the joints within limits and the FK within tolerance.
    auto verified = [&](const Eigen::VectorXd& q, const Pose& target) {
        for (int k = 0; k < chain.dof(); ++k)
            if (q[k] < lo[k] - 1e-12 || q[k] > hi[k] + 1e-12) return false;
        const Pose p = forwardKinematics(chain, q);
        return std::max((p.t - target.t).cwiseAbs().maxCoeff(), logSO3(target.R * p.R.transpose()).cwiseAbs().maxCoeff()) <= 1e-5;
    };
    Stats ours;
    IkOptions o;
    for (int i = 0; i < n; ++i) {
        o.seed = uint64_t(i) + 1;
        auto t0 = Clock::now();
        IkResult r = solveIk(chain, targets[size_t(i)], seed, o);
        ours.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        ours.solved += r.solved && verified(r.q, targets[size_t(i)]);
    }
    ours.print("nullspace-studio solveIk", n);
#ifdef NSS_WITH_KDL
    KDL::Chain kc = toKdl(chain);
    KDL::JntArray qmin(chain.dof()), qmax(chain.dof()), qs(chain.dof()), qout(chain.dof());
    for (int k = 0; k < chain.dof(); ++k) { qmin(k) = lo[k]; qmax(k) = hi[k]; qs(k) = seed[k]; }
    KDL::ChainFkSolverPos_recursive fk(kc);
    KDL::ChainIkSolverVel_pinv vel(kc);
    // As TRAC-IK's ik_tests runs KDL: one Newton iteration per call, called again from where it stopped until it
    // converges or the same 5 ms our solver has run out (100 iterations once stop long before the time is up).
    KDL::ChainIkSolverPos_NR_JL ik(kc, qmin, qmax, fk, vel, 1, 1e-5);
    Stats kdl;
    for (int i = 0; i < n; ++i) {
        const KDL::Frame target = toKdl(targets[size_t(i)]);
        KDL::JntArray from = qs;
        int rc = -1;
        auto t0 = Clock::now();
        double elapsed = 0;
        do {
            rc = ik.CartToJnt(from, target, qout);
            from = qout;
            elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
        } while (rc < 0 && elapsed < o.timeoutMs / 1000);
        kdl.ms.push_back(1000 * elapsed);
        kdl.solved += rc >= 0 && verified(qout.data, targets[size_t(i)]);
    }
    kdl.print("KDL ChainIkSolverPos_NR_JL", n);
    double a = 0, b = 0;
    for (double v : ours.ms) a += v;
    for (double v : kdl.ms) b += v;
    std::printf("  mean time ratio (ours / KDL): %.3f\n", a / b);
#endif
}

} // namespace

int main(int argc, char** argv)
{
    const std::string robots = argc > 1 && argv[1][0] ? argv[1] : NSS_ROBOTS;
    const int n = argc > 2 ? std::atoi(argv[2]) : 10000;
    RobotModel ur5 = loadUrdf(robots + "/ur5/ur5.urdf"), icub = loadUrdf(robots + "/icub/icub_upper_body.urdf");
    run("UR5 base -> tool0", makeChain(ur5, "base", "tool0"), n);
    run("iCub arm torso_yaw_link -> l_hand_dh_frame", makeChain(icub, "torso_yaw_link", "l_hand_dh_frame"), n);
    run("iCub torso + arm root_link -> l_hand_dh_frame", makeChain(icub, "root_link", "l_hand_dh_frame"), n);
    return 0;
}
