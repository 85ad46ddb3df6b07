// The command-line contract of INTERFACES.md, end to end: synth -> fit -> sample -> distance, exit codes,
// one-line errors, atomic outputs.
#include "../model/c3d_writer.h"
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/io/project_format.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/synth/synth.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Outcome
{
    int status;
    std::string out, err;
};

class Cli : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path() / ("nss_cli_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string path(const std::string& n) const { return (dir / n).string(); }
    // The bundled tea task plays through on each robot: nine steps solved, one plan row each, the
    // robot's own joints in the header.
    void expectTeaTaskSolves(const std::string& file, const std::string& firstJoints)
    {
        const std::string tea = std::string(NSS_DEMOS) + "/../tasks/tea/" + file;
        Outcome r = run("sequence " + tea + " -o " + path("plan.csv"));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.err.find("solved 9 of 9 steps"), std::string::npos) << r.err;
        std::istringstream in(slurp(path("plan.csv")));
        std::string header, line;
        std::getline(in, header);
        EXPECT_EQ(header.rfind("step,name," + firstJoints, 0), 0u) << header;
        int rows = 0;
        while (std::getline(in, line)) ++rows;
        EXPECT_EQ(rows, 9);
    }
    static std::string slurp(const std::string& p)
    {
        std::ifstream in(p, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    Outcome run(const std::string& args, const std::string& prefix = "") const
    {
        std::string cmd = prefix + std::string(NSS_EXE) + " " + args + " >" + path("stdout.txt") + " 2>" + path("stderr.txt") + " </dev/null";
        int st = std::system(cmd.c_str());
        return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(path("stdout.txt")), slurp(path("stderr.txt"))};
    }
    fs::path dir;
};

std::string data(const std::string& n) { return std::string(NSS_TEST_DATA) + "/" + n; }

} // namespace

TEST_F(Cli, VersionAndHelpOnEveryCommand)
{
    Outcome v = run("--version");
    EXPECT_EQ(v.status, 0);
    EXPECT_NE(v.out.find("nullspace-studio"), std::string::npos);
    for (const char* c : {"fit", "sample", "distance", "synth"}) {
        Outcome h = run(std::string(c) + " --help");
        EXPECT_EQ(h.status, 0) << c;
        EXPECT_NE(h.out.find("--"), std::string::npos) << c;
    }
    // Without a display (a batch job, ssh), no command is a usage error, not an editor that cannot start;
    // a word that is neither a command nor a file is one everywhere.
    const std::string saved = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
    unsetenv("DISPLAY");
    const char* platform = std::getenv("QT_QPA_PLATFORM");
    const std::string savedPlatform = platform ? platform : "";
    unsetenv("QT_QPA_PLATFORM");
    Outcome none = run("");
    if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
    if (!savedPlatform.empty()) setenv("QT_QPA_PLATFORM", savedPlatform.c_str(), 1);
    EXPECT_EQ(none.status, 2);
    EXPECT_EQ(run("frobnicate").status, 2);
}

TEST_F(Cli, FitSampleDistanceEndToEnd)
{
    ASSERT_EQ(run("synth grasp --seed 3 -o " + path("grasp.csv")).status, 0);
    Outcome fit = run("fit " + path("grasp.csv") + " --fixed Cup --constrained Hand -o " + path("grasp.skill.json"));
    ASSERT_EQ(fit.status, 0) << fit.err;
    EXPECT_NE(fit.err.find("cylindrical"), std::string::npos) << fit.err;
    nss::Skill skill = nss::readSkillFile(path("grasp.skill.json"));
    const auto& d = skill.document;
    EXPECT_EQ(d["format"], "nullspace-studio.skill");
    EXPECT_EQ(d["version"], 1);
    EXPECT_EQ(d["fixed"], "Cup");
    EXPECT_EQ(d["constrained"], "Hand");
    EXPECT_EQ(d["nullspace"]["model"], "cylindrical");
    EXPECT_EQ(d["nullspace"]["dof"], 2);
    EXPECT_TRUE(d["constraints"].is_array());
    for (const char* k : {"samples", "frames", "rms_translation_m", "rms_rotation_rad", "candidates"})
        EXPECT_TRUE(d["fit"].contains(k)) << k;
    for (const auto& c : d["fit"]["candidates"])
        for (const char* k : {"model", "dof", "rms_translation_m", "rms_rotation_rad", "accepted"})
            EXPECT_TRUE(c.contains(k)) << k;

    Outcome s1 = run("sample " + path("grasp.skill.json") + " --count 500 --seed 9 -o " + path("poses.csv"));
    ASSERT_EQ(s1.status, 0) << s1.err;
    Outcome s2 = run("sample " + path("grasp.skill.json") + " --count 500 --seed 9");
    EXPECT_EQ(slurp(path("poses.csv")), s2.out);  // same seed, same poses
    EXPECT_EQ(s2.out.substr(0, 18), "x,y,z,qx,qy,qz,qw\n");
    EXPECT_NE(run("sample " + path("grasp.skill.json") + " --count 500 --seed 10").out, s2.out);

    Outcome dist = run("distance " + path("grasp.skill.json") + " " + path("poses.csv") + " -o " + path("dist.csv"));
    ASSERT_EQ(dist.status, 0) << dist.err;
    std::istringstream in(slurp(path("dist.csv")));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "translation_m,rotation_rad");
    int rows = 0;
    while (std::getline(in, line)) {
        ++rows;
        double t = std::stod(line.substr(0, line.find(','))), r = std::stod(line.substr(line.find(',') + 1));
        EXPECT_LT(t, 1e-6);  // sampled poses lie in the nullspace
        EXPECT_LT(r, 1e-6);
    }
    EXPECT_EQ(rows, 500);

    // A pose 5 cm out from the cup wall, with the hand orientation of the first sample.
    std::ofstream(path("off.csv")) << "x,y,z,qx,qy,qz,qw\n0.115,0,0,0.5,0.5,0.5,0.5\n";
    Outcome off = run("distance " + path("grasp.skill.json") + " " + path("off.csv"));
    ASSERT_EQ(off.status, 0) << off.err;
    double t = std::stod(off.out.substr(off.out.find('\n') + 1));
    EXPECT_NEAR(t, 0.05, 0.005);
}

TEST_F(Cli, FitDetectsShortHoldsWithRestsAndSaysWhatToChangeWhenTheyAreShorterStill)
{
    // Holds of 0.3 s at 60 Hz with rests between: found without --frames, the report says how.
    ASSERT_EQ(run("synth grasp --seed 8 --rate 60 --hold 0.3 --rest 1.5 --noise 0.5,0.3 -o " + path("short.csv") +
                  " --truth " + path("short.truth.json")).status, 0);
    Outcome fit = run("fit " + path("short.csv") + " --fixed Cup --constrained Hand -o " + path("short.skill.json"));
    ASSERT_EQ(fit.status, 0) << fit.err;
    EXPECT_NE(fit.err.find("(dwell)"), std::string::npos) << fit.err;
    EXPECT_NE(fit.err.find("held again and again (rests)"), std::string::npos) << fit.err;
    const nss::Json skill = nss::Json::parse(slurp(path("short.skill.json")));
    const nss::Json truth = nss::Json::parse(slurp(path("short.truth.json")));
    EXPECT_EQ(skill["fit"]["frames"].size(), truth["segments"].size());
    EXPECT_EQ(skill["fit"]["detection"]["confidence"].size(), truth["segments"].size());
    EXPECT_GT(skill["fit"]["detection"]["noise"]["translation_m"].get<double>(), 0.0001);
    // Stills of ~0.2 s are not holds: the message says what was seen and how to change it here.
    ASSERT_EQ(run("synth move --seed 8 --hold 0.06 --demos 8 -o " + path("shorter.csv")).status, 0);
    Outcome none = run("fit " + path("shorter.csv") + " --fixed Table --constrained Cup");
    EXPECT_EQ(none.status, 1);
    EXPECT_NE(none.err.find("shorter than the 0.25 s a hold needs"), std::string::npos) << none.err;
    EXPECT_NE(none.err.find("--min-hold"), std::string::npos) << none.err;
    Outcome relaxed = run("fit " + path("shorter.csv") + " --fixed Table --constrained Cup --min-hold 0.1");
    EXPECT_EQ(relaxed.status, 0) << relaxed.err;
    EXPECT_EQ(nss::Json::parse(relaxed.out)["fit"]["frames"].size(), 8u);
}

TEST_F(Cli, AC3dTakeOfMarkersOnlyIsFittedThroughBodiesBuiltFromThem)
{
    // The grasp as a Vicon-style C3D would hold it: four markers on the cup and on the hand, no rigid
    // bodies, millimetres, the DEC processor; the bodies are built from the markers (OBJECTS.json).
    nss::SynthTake take = nss::synthesizeSkill("grasp");
    const nss::Vec3 tpl[4] = {{0.04, 0, 0}, {-0.02, 0.03, 0.01}, {0, -0.025, 0.035}, {0.01, 0.02, -0.03}};
    nss::test::C3dSpec s;
    s.processor = 85;
    s.rate = float(take.recording.frameRate);
    s.first = take.recording.frames.front();
    for (const char* body : {"Cup", "Hand"})
        for (int k = 1; k <= 4; ++k) s.labels.push_back(std::string(body) + ":" + std::to_string(k));
    for (size_t f = 0; f < take.recording.frameCount(); ++f) {
        std::vector<std::array<float, 4>> row;
        for (const auto& b : take.recording.bodies)
            for (const auto& m : tpl) {
                if (!b.valid(f)) { row.push_back({0, 0, 0, -1}); continue; }
                const nss::Vec3 x = b.pose(f) * m * 1000;
                row.push_back({float(x.x()), float(x.y()), float(x.z()), 1});
            }
        s.data.push_back(row);
    }
    nss::test::saveC3d(path("grasp.c3d"), s);
    std::ofstream(path("markers.json")) << R"({"objects": [
        {"name": "cup", "body": "Cup", "markers": ["Cup:1", "Cup:2", "Cup:3", "Cup:4"],
         "marker_positions": [[0.04, 0, 0], [-0.02, 0.03, 0.01], [0, -0.025, 0.035], [0.01, 0.02, -0.03]]},
        {"name": "hand", "body": "Hand", "markers": ["Hand:1", "Hand:2", "Hand:3", "Hand:4"],
         "marker_positions": [[0.04, 0, 0], [-0.02, 0.03, 0.01], [0, -0.025, 0.035], [0.01, 0.02, -0.03]]}]})";
    Outcome info = run("info " + path("grasp.c3d") + " --json");
    ASSERT_EQ(info.status, 0) << info.err;
    const nss::Json j = nss::Json::parse(info.out);
    EXPECT_EQ(j["format"], "c3d");
    EXPECT_EQ(j["markers"].size(), 8u);
    EXPECT_EQ(j["units"], "mm");
    EXPECT_EQ(j["first_frame"], s.first);
    Outcome fit = run("fit " + path("grasp.c3d") + " --fixed Cup --constrained Hand --objects " + path("markers.json"));
    ASSERT_EQ(fit.status, 0) << fit.err;
    EXPECT_EQ(nss::Json::parse(fit.out)["nullspace"]["model"], "cylindrical") << fit.err;
    // A malformed C3D: exit 3 and the byte at fault.
    std::ofstream(path("bad.c3d"), std::ios::binary) << std::string(600, '\x01');
    Outcome bad = run("info " + path("bad.c3d"));
    EXPECT_EQ(bad.status, 3);
    EXPECT_NE(bad.err.find("bad.c3d"), std::string::npos) << bad.err;
}

TEST_F(Cli, FitWithFramesPointAndPooledTakes)
{
    ASSERT_EQ(run("synth mix --seed 4 --demos 6 -o " + path("a.csv") + " --truth " + path("a.truth.json")).status, 0);
    ASSERT_EQ(run("synth mix --seed 5 --demos 6 --units Millimeters -o " + path("b.csv")).status, 0);
    auto truth = nss::readJsonFile(path("a.truth.json"));
    std::string frames;
    for (const auto& s : truth["segments"]) frames += (frames.empty() ? "" : ",") + std::to_string(s[0].get<long>()) + "-" + std::to_string(s[1].get<long>());
    Outcome fit = run("fit " + path("a.csv") + " " + path("b.csv") + " --fixed Cup --constrained Spoon --point 0,-0.13,0 --frames " +
                  frames + " -o " + path("mix.json"));
    ASSERT_EQ(fit.status, 0) << fit.err;
    auto skill = nss::readJsonFile(path("mix.json"));
    EXPECT_EQ(skill["nullspace"]["model"], "circle×oneparallel");
    EXPECT_EQ(skill["fit"]["segments"], "given");
    // Pooled: two takes, detected segments in both.
    Outcome pooled = run("fit " + path("a.csv") + " " + path("b.csv") + " --fixed Cup --constrained Spoon --point 0,-0.13,0 -o " + path("pooled.json"));
    ASSERT_EQ(pooled.status, 0) << pooled.err;
    auto p = nss::readJsonFile(path("pooled.json"));
    EXPECT_EQ(p["nullspace"]["model"], "circle×oneparallel");
    EXPECT_EQ(p["provenance"]["takes"].size(), 2u);
    EXPECT_FALSE(p["provenance"]["takes"][1]["frames"].empty());
}

TEST_F(Cli, ObjectGeometryAsTheFixedFrame)
{
    ASSERT_EQ(run("synth grasp --seed 3 -o " + path("g.csv")).status, 0);
    Outcome fit = run("fit " + path("g.csv") + " --fixed Cup/axis --constrained Hand --objects " + data("objects/cup.json") + " -o " + path("s.json"));
    ASSERT_EQ(fit.status, 0) << fit.err;
    auto s = nss::readJsonFile(path("s.json"));
    EXPECT_EQ(s["nullspace"]["model"], "cylindrical");
    // In the frame of the cup's axis geometry (z along the cup's y), the fitted axis is that frame's z.
    std::vector<double> pt = s["nullspace"]["parameters"]["point"];
    std::vector<double> ax = s["nullspace"]["parameters"]["axis"];
    EXPECT_GT(std::abs(ax[2]), 0.999);
    EXPECT_LT(std::hypot(pt[0], pt[1]), 0.002);
    EXPECT_EQ(run("fit " + path("g.csv") + " --fixed Cup/handle --constrained Hand --objects " + data("objects/cup.json")).status, 3);
    EXPECT_EQ(run("fit " + path("g.csv") + " --fixed Cup/lip --constrained Hand").status, 2);
}

TEST_F(Cli, BadInputExitsThreeWithOneLineAndLeavesOutputsAlone)
{
    std::ofstream(path("keep.json")) << "previous content\n";
    Outcome r = run("fit " + data("motive/bad_number.csv") + " --fixed device02 --constrained device02 -o " + path("keep.json"));
    EXPECT_EQ(r.status, 3);
    EXPECT_EQ(r.err, data("motive/bad_number.csv") + ":9: column 5: 'zero' is not a finite number\n");
    EXPECT_EQ(slurp(path("keep.json")), "previous content\n");

    Outcome missing = run("fit " + data("motive/motive123_resaved.csv") + " --fixed Table --constrained device02");
    EXPECT_EQ(missing.status, 3);
    EXPECT_NE(missing.err.find("no rigid body 'Table'"), std::string::npos) << missing.err;
    EXPECT_NE(missing.err.find("'bird 2:left'"), std::string::npos) << missing.err;

    EXPECT_EQ(run("sample " + data("skills/future_version.json") + " --count 3").status, 3);
    std::ofstream(path("bad.csv")) << "x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,0,0,0,nan,1\n";
    ASSERT_EQ(run("synth pour -o " + path("p.csv")).status, 0);
    ASSERT_EQ(run("fit " + path("p.csv") + " --fixed Cup --constrained Bottle -o " + path("p.json")).status, 0);
    Outcome bad = run("distance " + path("p.json") + " " + path("bad.csv"));
    EXPECT_EQ(bad.status, 3);
    EXPECT_EQ(bad.err.rfind(path("bad.csv") + ":3: ", 0), 0u) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1);
}

TEST_F(Cli, UsageErrorsExitTwoAndNothingFitsExitsOne)
{
    ASSERT_EQ(run("synth place -o " + path("p.csv")).status, 0);
    EXPECT_EQ(run("fit " + path("p.csv") + " --fixed Table").status, 2);
    EXPECT_EQ(run("fit " + path("p.csv") + " --fixed Table --constrained Bottle --max-error 8").status, 2);
    EXPECT_EQ(run("fit " + path("p.csv") + " --fixed Table --constrained Bottle --frames 10-5").status, 2);
    EXPECT_EQ(run("fit " + path("p.csv") + " --fixed Table --constrained Bottle --frames 2:1000-2000").status, 2);
    EXPECT_EQ(run("sample " + path("p.csv") + " --count 0").status, 2);
    // Only 0-DoF candidates for a 3-DoF skill: nothing fits.
    Outcome none = run("fit " + path("p.csv") + " --fixed Table --constrained Bottle --models point×fixed -o " + path("none.json"));
    EXPECT_EQ(none.status, 1);
    EXPECT_NE(none.err.find("no model explains"), std::string::npos) << none.err;
    EXPECT_FALSE(fs::exists(path("none.json")));
}

TEST_F(Cli, ExportedUrdfJointsAreTheSkillExactly)
{
    // Each of the six skills fitted, exported, and read back as a robot by the URDF loader (urdfdom): random
    // joint values within the limits land in the skill, and its samples are reached by some joint values.
    struct Demo
    {
        const char *skill, *fixed, *constrained;
    };
    const Demo demos[] = {{"grasp", "Cup", "Hand"},   {"place", "Table", "Bottle"},        {"move", "Table", "Cup"},
                          {"pull", "Table", "Hand"},  {"mix", "Cup", "Spoon/tip"},         {"pour", "Cup", "Bottle"}};
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    nss::Rng rng(5);
    for (const auto& d : demos) {
        SCOPED_TRACE(d.skill);
        ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/" + d.skill + ".csv --fixed " + d.fixed + " --constrained " +
                      d.constrained + " --objects " + lib + " -o " + path("s.json")).status, 0);
        Outcome e = run("export " + path("s.json") + " --format urdf --fixed-frame world -o " + path("s.urdf"));
        ASSERT_EQ(e.status, 0) << e.err;
        EXPECT_NE(e.err.find("(exact)"), std::string::npos) << e.err;
        const nss::Skill skill = nss::readSkillFile(path("s.json"));
        const nss::RobotModel robot = nss::loadUrdf(path("s.urdf"));
        EXPECT_TRUE(robot.warnings.empty());
        const nss::KinematicChain chain = nss::makeChain(robot, "world", skill.constrained);
        ASSERT_EQ(chain.dof(), skill.nullspace->dof());
        const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
        for (int k = 0; k < 100; ++k) {
            Eigen::VectorXd q(chain.dof());
            for (int i = 0; i < chain.dof(); ++i)
                q[i] = std::isfinite(lo[i]) ? std::uniform_real_distribution<double>(lo[i], hi[i])(rng)
                                            : std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);  // continuous
            const nss::PoseResidual r = skill.nullspace->residual(nss::forwardKinematics(chain, q));
            ASSERT_LT(r.translation, 1e-9);
            ASSERT_LT(r.rotation, 1e-9);
        }
        for (int k = 0; k < 50; ++k) {
            const nss::Pose target = skill.nullspace->sample(rng);
            nss::IkOptions ik;
            ik.tolerance = 1e-10;
            ik.timeoutMs = 50;
            const nss::IkResult reached = nss::solveIk(chain, target, chain.midpoint(), ik);
            ASSERT_TRUE(reached.solved) << "sample " << k;
            for (int i = 0; i < chain.dof(); ++i) EXPECT_TRUE(reached.q[i] >= lo[i] - 1e-12 && reached.q[i] <= hi[i] + 1e-12);
        }
    }
    // A model no joint chain holds is refused, naming it, and nothing is written.
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand -o " + path("g.json")).status, 0);
    nss::Json doc = nss::readJsonFile(path("g.json"));
    auto box = nss::makeModel("point×so3");
    std::vector<nss::Pose> poses;
    for (int i = 0; i < 20; ++i) poses.push_back({nss::expSO3(nss::Vec3(0.1 * i, 0.02 * i, -0.03 * i)), nss::Vec3(0.1, 0, 0.2)});
    box->fit(poses, true);
    box->setBoundsFrom(poses);
    doc["nullspace"] = box->toJson();
    std::ofstream(path("box.json")) << doc.dump(2);
    Outcome refused = run("export " + path("box.json") + " --format urdf -o " + path("box.urdf"));
    EXPECT_EQ(refused.status, 1) << refused.err;
    EXPECT_NE(refused.err.find("point×so3 nullspace cannot be exported as URDF joints: its rotation bounds are a box of rotation vectors"),
              std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(path("box.urdf")));
}

namespace {

// The numbers after `key:` on the first line holding it from `from` on (a flow-style YAML value).
std::vector<double> yamlNumbers(const std::string& text, const std::string& key, size_t& from)
{
    const size_t at = text.find(key + ":", from);
    if (at == std::string::npos) return {};
    const size_t end = text.find('\n', at);
    from = end;
    std::vector<double> v;
    std::string line = text.substr(at + key.size() + 1, end - at - key.size() - 1);
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (size_t i = 0; i < line.size();) {
        const size_t j = line.find_first_of("-0123456789.", i);
        if (j == std::string::npos) break;
        if (j > 0 && std::isalpha(static_cast<unsigned char>(line[j - 1]))) { i = j + 1; continue; }
        size_t used = 0;
        v.push_back(std::stod(line.substr(j), &used));
        i = j + used;
    }
    return v;
}

// A 4x4 transform as the tsr library writes it: nested rows.
nss::Pose poseOf(const nss::Json& rows)
{
    nss::Pose p;
    for (size_t r = 0; r < 3; ++r) {
        for (size_t c = 0; c < 3; ++c) p.R(long(r), long(c)) = rows.at(r).at(c).get<double>();
        p.t[long(r)] = rows.at(r).at(3).get<double>();
    }
    return p;
}

// One region of a TSR file (a single region, or one of a chain's "tsrs").
struct TsrRegion
{
    nss::Pose T0w, Twe;
    double B[6][2];
};

std::vector<TsrRegion> tsrRegions(const nss::Json& file)
{
    std::vector<TsrRegion> out;
    for (const nss::Json& j : file.contains("tsrs") ? file["tsrs"] : nss::Json::array({file})) {
        TsrRegion g{poseOf(j["T0_w"]), poseOf(j["Tw_e"]), {}};
        for (size_t k = 0; k < 6; ++k) g.B[k][0] = j["Bw"][k][0].get<double>(), g.B[k][1] = j["Bw"][k][1].get<double>();
        out.push_back(g);
    }
    return out;
}

} // namespace

TEST_F(Cli, ExportAttachesTheGraspToTheUr5AsOneChain)
{
    // The demo grasp on the bundled UR5's tool0 (through a TCP): one chain from the robot's root to 'Cup' whose
    // joint values put the hand on the skill; wrong requests exit with a message, writing nothing.
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand --objects " + lib + " -o " + path("g.json")).status, 0);
    const std::string ur5 = std::string(NSS_ROBOTS) + "/ur5/ur5.urdf";
    Outcome e = run("export " + path("g.json") + " --format urdf --attach " + ur5 + " --tip tool0 --tcp 0,0,0.1,0,0,0,1 -o " + path("a.urdf"));
    ASSERT_EQ(e.status, 0) << e.err;
    EXPECT_NE(e.err.find("2 joints reversed, one chain from the robot's root to link 'Cup'"), std::string::npos) << e.err;
    const nss::Skill skill = nss::readSkillFile(path("g.json"));
    const nss::RobotModel robot = nss::loadUrdf(path("a.urdf"));
    const nss::KinematicChain toCup = nss::makeChain(robot, "base_link", "Cup"), toHand = nss::makeChain(robot, "base_link", "Hand");
    ASSERT_EQ(toCup.dof(), 8);
    nss::Rng rng(8);
    const Eigen::VectorXd lo = toCup.lower(), hi = toCup.upper();
    for (int k = 0; k < 50; ++k) {
        Eigen::VectorXd q(toCup.dof());
        for (int i = 0; i < toCup.dof(); ++i) q[i] = std::uniform_real_distribution<double>(std::max(lo[i], -M_PI), std::min(hi[i], M_PI))(rng);
        const nss::PoseResidual r = skill.nullspace->residual(nss::forwardKinematics(toCup, q).inverse() * nss::forwardKinematics(toHand, q.head(6)));
        ASSERT_LT(r.translation, 1e-9);
        ASSERT_LT(r.rotation, 1e-9);
    }
    for (const std::string& bad : {" --format urdf --attach " + ur5 + " --tip no_such_link", " --format tsr --attach " + ur5 + " --tip tool0",
                                   " --format urdf --attach " + ur5, std::string(" --format urdf --tcp 0,0,0,0,0,0,1")}) {
        Outcome b = run("export " + path("g.json") + bad + " -o " + path("bad.urdf"));
        EXPECT_NE(b.status, 0) << bad;
        EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
        EXPECT_FALSE(fs::exists(path("bad.urdf"))) << bad;
    }
}

TEST_F(Cli, ExportedRegionsHoldTheSkillWithinTheirStatedError)
{
    // TSR and MoveIt constraints for the six skills, read back as a planner would: poses drawn over the
    // region lie within the stated error of the skill, and the skill's own samples lie in the region.
    struct Demo
    {
        const char *skill, *fixed, *constrained;
        bool exactTsr;
    };
    const Demo demos[] = {{"grasp", "Cup", "Hand", true},    {"pour", "Cup", "Bottle", true},    {"place", "Table", "Bottle", true},
                          {"move", "Table", "Cup", true},    {"mix", "Cup", "Spoon/tip", false}, {"pull", "Table", "Hand", true}};
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    nss::Rng rng(17);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (const auto& d : demos) {
        SCOPED_TRACE(d.skill);
        ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/" + d.skill + ".csv --fixed " + d.fixed + " --constrained " +
                      d.constrained + " --objects " + lib + " -o " + path("s.json")).status, 0);
        const nss::Skill skill = nss::readSkillFile(path("s.json"));
        // TSR: T0_w * [R(rpy), xyz] * Tw_e over the box Bw, or a chain of them (each from where the last ends).
        Outcome e = run("export " + path("s.json") + " --format tsr -o " + path("s.tsr.json"));
        ASSERT_EQ(e.status, 0) << e.err;
        const nss::Json tsr = nss::readJsonFile(path("s.tsr.json"));
        EXPECT_EQ(tsr["approximation"] == "exact", d.exactTsr) << e.err;
        EXPECT_NE(e.err.find(d.exactTsr ? ": exact" : "outer approximation, largest error"), std::string::npos) << e.err;
        const std::vector<TsrRegion> regions = tsrRegions(tsr);
        const double errM = tsr["max_error_m"].get<double>(), errRad = tsr["max_error_rad"].get<double>();
        if (d.exactTsr) {
            EXPECT_TRUE(errM == 0 && errRad == 0);
        }
        for (int i = 0; i < 2000; ++i) {
            nss::Pose x = regions.front().T0w;
            for (const TsrRegion& g : regions) {
                double b[6];
                for (int k = 0; k < 6; ++k) b[k] = uniform(g.B[k][0], g.B[k][1]);
                const nss::Mat3 R = nss::rotAxis(nss::Vec3::UnitZ(), b[5]) * nss::rotAxis(nss::Vec3::UnitY(), b[4]) * nss::rotAxis(nss::Vec3::UnitX(), b[3]);
                x = x * nss::Pose{R, nss::Vec3(b[0], b[1], b[2])} * g.Twe;
            }
            const nss::PoseResidual r = skill.nullspace->residual(x);
            const double L = nss::PoseMetric().lengthScale;  // a bound, for outer regions: none beyond it (see MoveIt below)
            ASSERT_LE(std::hypot(r.translation, L * r.rotation), std::hypot(errM, L * errRad) + 1e-9);
        }
        if (regions.size() == 1) {  // a chain holds a pose where its coordinates reach it (tests/python)
            const TsrRegion& g = regions.front();
            int inside = 0;
            for (int i = 0; i < 2000; ++i) {
                const nss::Pose w = g.T0w.inverse() * skill.nullspace->sample(rng) * g.Twe.inverse();
                const nss::Vec3 rpy = nss::urdfRpy(w.R);
                bool in = true;
                for (int k = 0; k < 6; ++k) {
                    double v = k < 3 ? w.t[k] : rpy[k - 3];
                    if (k >= 3) v -= 2 * M_PI * std::round((v - 0.5 * (g.B[k][0] + g.B[k][1])) / (2 * M_PI));
                    in = in && v >= g.B[k][0] - 1e-9 && v <= g.B[k][1] + 1e-9;
                }
                inside += in;
            }
            EXPECT_EQ(inside, 2000);
        }
        // MoveIt: the link's origin in the oriented box, its rotation vector from the target within the tolerances.
        Outcome m = run("export " + path("s.json") + " --format moveit -o " + path("s.yaml"));
        ASSERT_EQ(m.status, 0) << m.err;
        EXPECT_NE(m.err.find("outer approximation, largest error"), std::string::npos) << m.err;
        const std::string yaml = slurp(path("s.yaml"));
        // One constraint, or alternatives under goal_constraints (MoveIt takes any one): each a box and tolerances.
        struct Alternative
        {
            nss::Mat3 boxR, target;
            nss::Vec3 centre, dims, tol;
        };
        std::vector<Alternative> alternatives;
        for (size_t at = 0;;) {
            const std::vector<double> dims = yamlNumbers(yaml, "dimensions", at);
            if (dims.empty()) break;
            const std::vector<double> pos = yamlNumbers(yaml, "position", at), boxQ = yamlNumbers(yaml, "orientation", at),
                                      targetQ = yamlNumbers(yaml, "orientation", at), tx = yamlNumbers(yaml, "absolute_x_axis_tolerance", at),
                                      ty = yamlNumbers(yaml, "absolute_y_axis_tolerance", at), tz = yamlNumbers(yaml, "absolute_z_axis_tolerance", at);
            ASSERT_TRUE(dims.size() == 3 && pos.size() == 3 && boxQ.size() == 4 && targetQ.size() == 4 && tx.size() == 1 && ty.size() == 1 &&
                        tz.size() == 1) << yaml;
            alternatives.push_back({nss::Quat(boxQ[3], boxQ[0], boxQ[1], boxQ[2]).toRotationMatrix(),
                                    nss::Quat(targetQ[3], targetQ[0], targetQ[1], targetQ[2]).toRotationMatrix(), nss::Vec3(pos[0], pos[1], pos[2]),
                                    nss::Vec3(dims[0], dims[1], dims[2]), nss::Vec3(tx[0], ty[0], tz[0])});
        }
        ASSERT_FALSE(alternatives.empty()) << yaml;
        EXPECT_EQ(alternatives.size() > 1, yaml.find("goal_constraints:") != std::string::npos);
        double statedM = -1, statedRad = -1;
        ASSERT_EQ(std::sscanf(yaml.c_str() + yaml.find("lie within ") + 11, "%lf m and %lf rad", &statedM, &statedRad), 2) << yaml;
        EXPECT_LE(statedM, 0.005) << yaml.substr(0, 400);  // together within 5 mm and 3 degrees
        EXPECT_LE(statedRad, 3 * M_PI / 180) << yaml.substr(0, 400);
        int held = 0;
        for (int i = 0; i < 2000; ++i) {
            const nss::Pose x = skill.nullspace->sample(rng);
            held += std::any_of(alternatives.begin(), alternatives.end(), [&](const Alternative& a) {
                const nss::Vec3 u = a.boxR.transpose() * (x.t - a.centre), w = nss::logSO3(a.target.transpose() * x.R);
                return (u.cwiseAbs().array() <= 0.5 * a.dims.array() + 1e-9).all() && (w.cwiseAbs().array() <= a.tol.array() + 1e-9).all();
            });
        }
        EXPECT_EQ(held, 2000);
        // The bound says a pose of the skill lies within both; the residual's nearest pose weighs the two
        // (the length scale), so it is held to their weighed sum.
        auto combined = [](double m, double rad) { return std::hypot(m, nss::PoseMetric().lengthScale * rad); };
        int within = 0;
        for (int i = 0; i < 2000; ++i) {
            const Alternative& a = alternatives[size_t(i) % alternatives.size()];
            nss::Vec3 u, w;
            for (int k = 0; k < 3; ++k) u[k] = uniform(-0.5, 0.5) * a.dims[k], w[k] = uniform(-1, 1) * a.tol[k];
            const nss::PoseResidual r = skill.nullspace->residual({a.target * nss::expSO3(w), a.centre + a.boxR * u});
            ASSERT_LE(combined(r.translation, r.rotation), combined(statedM, statedRad) + 1e-9);  // a bound: none beyond it
            within += r.translation <= 0.005 && r.rotation <= 3 * M_PI / 180;
        }
        EXPECT_GE(within, 0.95 * 2000);  // as MoveIt samples the goals: within 5 mm and 3 degrees of the skill
    }
}

TEST_F(Cli, BundledDemosAreReproducibleAndFitAsThePaperSays)
{
    struct Demo
    {
        const char *skill, *fixed, *constrained, *model, *constraint;  // the paper's first constraint
    };
    const Demo demos[] = {{"grasp", "Cup", "Hand", "cylindrical", "Concentric(Hand/grasp_axis, Cup/axis)"},
                          {"place", "Table", "Bottle", "plane×oneparallel", "Coincident(Bottle/bottom, Table/top)"},
                          {"move", "Table", "Cup", "r3×oneparallel", "Parallel(Cup/bottom, Table/top)"},
                          {"pull", "Table", "Hand/pinch_point", "line×oneparallel", "Coincident(Hand/pinch_point, Table/pull_line)"},
                          {"mix", "Cup", "Spoon/tip", "circle×oneparallel", "Coincident(Spoon/tip, Cup/stir_circle)"},
                          {"pour", "Cup", "Bottle", "revolute", "Coincident(Bottle/lip, Cup/pour_point)"}};
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    for (const auto& d : demos) {
        const std::string bundled = std::string(NSS_DEMOS) + "/" + d.skill + ".csv";
        ASSERT_EQ(run(std::string("synth ") + d.skill + " --seed 2026 -o " + path("regen.csv")).status, 0);
        EXPECT_TRUE(slurp(path("regen.csv")) == slurp(bundled)) << d.skill << ": run resources/demos/regenerate.sh";
        Outcome fit = run("fit " + bundled + " --fixed " + d.fixed + " --constrained " + d.constrained + " --objects " + lib +
                          " -o " + path("s.json"));
        ASSERT_EQ(fit.status, 0) << fit.err;
        auto skill = nss::readJsonFile(path("s.json"));
        EXPECT_EQ(skill["nullspace"]["model"], d.model) << d.skill;
        ASSERT_FALSE(skill["constraints"].empty()) << d.skill;
        const auto& c = skill["constraints"][0];
        std::string got = c["type"].get<std::string>() + "(" + c["constrained"]["body"].get<std::string>() + "/" +
                          c["constrained"]["geometry"].get<std::string>() + ", " + c["fixed"]["body"].get<std::string>() + "/" +
                          c["fixed"]["geometry"].get<std::string>() + ")";
        EXPECT_EQ(got, d.constraint) << d.skill;
    }
    ASSERT_EQ(run("synth objects -o " + path("objects")).status, 0);
    for (const auto& f : fs::directory_iterator(std::string(NSS_DEMOS) + "/../objects"))
        EXPECT_TRUE(slurp(f.path().string()) == slurp(path("objects/" + f.path().filename().string()))) << f.path();
    ASSERT_EQ(run("synth tea --seed 2026 -o " + path("tea.csv") + " --truth " + path("tea.json")).status, 0);
    EXPECT_TRUE(slurp(path("tea.csv")) == slurp(std::string(NSS_DEMOS) + "/tea.csv")) << "run resources/demos/regenerate.sh";
    EXPECT_EQ(slurp(path("tea.json")), slurp(std::string(NSS_DEMOS) + "/tea.steps.json"));
}

TEST_F(Cli, BundledObjectsLoadAndTheirGeometriesServeAsFrames)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    nss::ObjectLibrary objects = nss::readObjectLibrary(lib);
    for (const char* body : {"Table", "Cup", "Bottle", "Tray", "Spoon", "Hand"}) {
        const nss::ObjectDef* o = objects.objectForBody(body);
        ASSERT_NE(o, nullptr) << body;
        EXPECT_GT(nss::loadMesh(nss::meshPath(objects, *o)).triangles.size(), 10u) << body;
    }
    // The mix demo from the spoon's tip and the pull demo from the hand's pinch point, named in the library.
    Outcome mix = run("fit " + std::string(NSS_DEMOS) + "/mix.csv --fixed Cup --constrained Spoon/tip --objects " + lib + " -o " + path("m.json"));
    ASSERT_EQ(mix.status, 0) << mix.err;
    EXPECT_EQ(nss::readJsonFile(path("m.json"))["nullspace"]["model"], "circle×oneparallel");
    Outcome pull = run("fit " + std::string(NSS_DEMOS) + "/pull.csv --fixed Table --constrained Hand/pinch_point --objects " + lib + " -o " + path("p.json"));
    ASSERT_EQ(pull.status, 0) << pull.err;
    EXPECT_EQ(nss::readJsonFile(path("p.json"))["nullspace"]["model"], "line×oneparallel");
}

TEST_F(Cli, MeshFitProposesGeometries)
{
    const std::string cup = std::string(NSS_DEMOS) + "/../objects/cup.stl";
    Outcome r = run("mesh-fit " + cup + " --name cup -o " + path("cup.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nss::readJsonFile(path("cup.json"));
    EXPECT_EQ(j["shape"], "revolved");
    EXPECT_NEAR(j["fit"]["radius_m"].get<double>(), 0.04, 0.001);
    EXPECT_NEAR(j["fit"]["height_m"].get<double>(), 0.10, 0.001);
    // The proposal is a valid object library entry.
    std::ofstream(path("lib.json")) << nss::Json({{"objects", {{{"name", "cup"}, {"body", "Cup"}, {"geometries", j["geometries"]}}}}}).dump();
    EXPECT_EQ(nss::readObjectLibrary(path("lib.json")).objects[0].geometries.size(), 5u);
    Outcome box = run("mesh-fit " + std::string(NSS_DEMOS) + "/../objects/tray.stl");
    ASSERT_EQ(box.status, 0) << box.err;
    EXPECT_NE(box.out.find("\"box\""), std::string::npos);
    std::ofstream(path("bad.stl")) << "solid x\nfacet\n";
    Outcome bad = run("mesh-fit " + path("bad.stl"));
    EXPECT_EQ(bad.status, 3);
    EXPECT_EQ(bad.err.rfind(path("bad.stl") + ": ", 0), 0u) << bad.err;
}

TEST_F(Cli, SymmetricCupGeneralisesTheGraspToTheWholeCircle)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    const std::string take = std::string(NSS_DEMOS) + "/grasp.csv";
    Outcome r = run("fit " + take + " --fixed Cup --constrained Hand --objects " + lib + " --symmetric -o " + path("g.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    auto s = nss::readJsonFile(path("g.json"));
    ASSERT_EQ(s["fit"]["generalised"].size(), 1u);
    EXPECT_EQ(s["fit"]["generalised"][0]["coordinate"], "theta");
    EXPECT_EQ(s["fit"]["generalised"][0]["about"], "Cup/wall");
    EXPECT_TRUE(s["nullspace"]["coordinates"][0]["full_circle"].get<bool>());
    for (const auto& c : s["constraints"]) EXPECT_NE(c.value("about", ""), "spin");  // no spin range left
    // Hands drawn from it stand all around the cup (the demonstrations covered 200 degrees).
    ASSERT_EQ(run("sample " + path("g.json") + " --count 2000 --seed 3 -o " + path("p.csv")).status, 0);
    std::istringstream in(slurp(path("p.csv")));
    std::string line;
    std::getline(in, line);
    std::vector<char> sector(36, 0);
    while (std::getline(in, line)) {
        double x = std::stod(line.substr(0, line.find(','))), z = std::stod(line.substr(line.find(',', line.find(',') + 1) + 1));
        sector[size_t((std::atan2(z, x) + M_PI) / (2 * M_PI) * 36) % 36] = 1;
    }
    EXPECT_EQ(std::count(sector.begin(), sector.end(), 1), 36);
    EXPECT_EQ(run("fit " + take + " --fixed Cup --constrained Hand --symmetric").status, 2);
}

TEST_F(Cli, SampleAndDistanceFollowAnEditedConstraint)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand --objects " + lib + " -o " + path("g.json")).status, 0);
    // The operator edits the height range: grasp between 4 and 6 cm above the cup's bottom.
    auto skill = nss::readJsonFile(path("g.json"));
    bool edited = false;
    for (auto& c : skill["constraints"])
        if (c["type"] == "Distance" && c["fixed"]["geometry"] == "bottom") {
            c["range"] = {0.04, 0.06};
            edited = true;
        }
    ASSERT_TRUE(edited);
    std::ofstream(path("edited.json")) << skill.dump(2);
    ASSERT_EQ(run("sample " + path("edited.json") + " --from-constraints --count 400 --seed 1 -o " + path("p.csv")).status, 0);
    std::istringstream in(slurp(path("p.csv")));
    std::string line;
    std::getline(in, line);
    double lo = 1, hi = -1;
    while (std::getline(in, line)) {
        double y = std::stod(line.substr(line.find(',') + 1));
        lo = std::min(lo, y + 0.05);  // height above the bottom plane (y = -5 cm in the cup frame)
        hi = std::max(hi, y + 0.05);
    }
    // (The constrained quantity is the height of the hand's plane across its grasp axis; its origin sits
    // within a fraction of a millimetre of that plane, as fitted.)
    EXPECT_GT(lo, 0.04 - 5e-4);
    EXPECT_LT(hi, 0.06 + 5e-4);
    EXPECT_LT(lo, 0.042);  // and the whole edited range is used
    EXPECT_GT(hi, 0.058);
    // distance --from-constraints measures against the edited set: its samples are in it, the fitted
    // skill's grasps near the rim are not.
    Outcome d = run("distance " + path("edited.json") + " " + path("p.csv") + " --from-constraints");
    ASSERT_EQ(d.status, 0) << d.err;
    std::istringstream dist(d.out);
    std::getline(dist, line);
    while (std::getline(dist, line)) EXPECT_LT(std::stod(line.substr(0, line.find(','))), 1e-6);
    // A constraint set that cannot be rebuilt is a failed job, not a crash.
    for (auto& c : skill["constraints"])
        if (c["type"] == "Concentric") c["type"] = "Perpendicular";
    std::ofstream(path("broken.json")) << skill.dump(2);
    Outcome broken = run("sample " + path("broken.json") + " --from-constraints --count 5");
    EXPECT_EQ(broken.status, 1);
    EXPECT_NE(broken.err.find("cannot rebuild"), std::string::npos) << broken.err;
}

TEST_F(Cli, RetargetTheGraspToATallerMug)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand --objects " + lib + " -o " + path("g.json")).status, 0);
    // A mug tracked as body "Mug": 14 cm tall, its bottom 7 cm below its frame (the cup's was 5 cm).
    auto objects = nss::readJsonFile(lib);
    nss::Json mug;
    for (const auto& o : objects["objects"])
        if (o["body"] == "Cup") mug = o;
    mug["name"] = "mug";
    mug["body"] = "Mug";
    for (auto& g : mug["geometries"])
        if (g["name"] == "bottom") g["point"] = {0, -0.07, 0};
    objects["objects"].push_back(mug);
    std::ofstream(path("objects.json")) << objects.dump(2);
    Outcome r = run("retarget " + path("g.json") + " --objects " + path("objects.json") + " --fixed Mug -o " + path("mug.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    auto s = nss::readJsonFile(path("mug.json"));
    EXPECT_EQ(s["fixed"], "Mug");
    EXPECT_EQ(s["constraints"][0]["fixed"]["body"], "Mug");
    // The grasps keep their 2-8 cm above the bottom: 2 cm lower in the mug's frame than in the cup's.
    auto heights = [&](const std::string& skill) {
        EXPECT_EQ(run("sample " + skill + " --count 500 --seed 4 -o " + path("h.csv")).status, 0);
        std::istringstream in(slurp(path("h.csv")));
        std::string line;
        std::getline(in, line);
        double lo = 1, hi = -1;
        while (std::getline(in, line)) {
            double y = std::stod(line.substr(line.find(',') + 1));
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
        return std::pair{lo, hi};
    };
    auto [cupLo, cupHi] = heights(path("g.json"));
    auto [mugLo, mugHi] = heights(path("mug.json"));
    EXPECT_NEAR(mugLo, cupLo - 0.02, 0.002);
    EXPECT_NEAR(mugHi, cupHi - 0.02, 0.002);
    // A mug without the geometry the skill names cannot take the skill.
    for (auto& o : objects["objects"])
        if (o["body"] == "Mug") o["geometries"].erase(o["geometries"].begin());  // drops "axis"
    std::ofstream(path("objects2.json")) << objects.dump(2);
    Outcome bad = run("retarget " + path("g.json") + " --objects " + path("objects2.json") + " --fixed Mug");
    EXPECT_EQ(bad.status, 3);
    EXPECT_NE(bad.err.find("no geometry 'axis'"), std::string::npos) << bad.err;
}

TEST_F(Cli, SolveTheGraspForTheUr5)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    const std::string urdf = std::string(NSS_ROBOTS) + "/ur5/ur5.urdf";
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand --objects " + lib + " -o " + path("g.json")).status, 0);
    std::ofstream(path("scene.json")) << R"({"objects": [{"name": "table", "pose": [-0.55, -0.1, 0, 0, 0, 0, 1], "box": [0.6, 0.8, 0.04]}]})";
    // The cup stands upright (its y along the robot's z) in front of the arm.
    const std::string cup = " --fixed-pose -0.45,-0.1,0.07,0.7071068,0,0,0.7071068";
    Outcome r = run("solve " + path("g.json") + " --robot " + urdf + " --base base --tip tool0" + cup + " --scene " + path("scene.json") +
                    " --count 20 --seed 3 -o " + path("sol.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("solved 20 of 20"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.substr(r.err.rfind("solved")), "solved 20 of 20\n");
    // Each row: joints within limits whose FK reaches the row's pose, which lies in the skill's nullspace.
    nss::RobotModel robot = nss::loadUrdf(urdf);
    nss::KinematicChain chain = nss::makeChain(robot, "base", "tool0");
    const nss::Pose fixed = nss::Pose::fromQuat(nss::Quat(0.7071068, 0.7071068, 0, 0), nss::Vec3(-0.45, -0.1, 0.07));
    std::istringstream in(slurp(path("sol.csv")));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line.substr(0, 19), "shoulder_pan_joint,");
    std::ofstream poses(path("reached.csv"));
    poses << "x,y,z,qx,qy,qz,qw\n";
    int rows = 0;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
        ASSERT_EQ(v.size(), 13u);
        Eigen::VectorXd q(6);
        for (int k = 0; k < 6; ++k) {
            q[k] = v[size_t(k)];
            EXPECT_GE(q[k], chain.lower()[k]);
            EXPECT_LE(q[k], chain.upper()[k]);
        }
        nss::Pose reached = fixed.inverse() * nss::forwardKinematics(chain, q);
        EXPECT_LT((reached.t - nss::Vec3(v[6], v[7], v[8])).norm(), 1e-9);
        EXPECT_GT(reached.t.y(), -0.05 + 0.015);  // the hand stays above the cup's bottom plane range
        poses.precision(17);
        for (size_t k = 6; k < 13; ++k) poses << v[k] << (k < 12 ? "," : "\n");  // the pose columns
        ++rows;
    }
    poses.close();
    EXPECT_EQ(rows, 20);
    Outcome d = run("distance " + path("g.json") + " " + path("reached.csv"));
    ASSERT_EQ(d.status, 0) << d.err;
    std::istringstream dist(d.out);
    std::getline(dist, line);
    while (std::getline(dist, line)) EXPECT_LT(std::stod(line.substr(0, line.find(','))), 1e-4);
    // A cup boxed in: every pose collides, and the report names the blocking pair.
    std::ofstream(path("boxed.json")) << R"({"objects": [{"name": "cage", "pose": [-0.45, -0.1, 0.1, 0, 0, 0, 1], "box": [0.4, 0.4, 0.3]}]})";
    Outcome boxed = run("solve " + path("g.json") + " --robot " + urdf + " --base base --tip tool0" + cup + " --scene " + path("boxed.json") + " --count 3");
    EXPECT_EQ(boxed.status, 1);
    EXPECT_NE(boxed.err.find("- cage"), std::string::npos) << boxed.err;
    EXPECT_NE(boxed.err.find("solved 0 of 3"), std::string::npos) << boxed.err;
    // Three metres away: out of reach.
    Outcome far = run("solve " + path("g.json") + " --robot " + urdf + " --base base --tip tool0 --fixed-pose 3,0,0,0,0,0,1 --count 1 --attempts 3");
    EXPECT_EQ(far.status, 1);
    EXPECT_NE(far.err.find("out of reach"), std::string::npos) << far.err;
}

TEST_F(Cli, ReachTheGraspForTheUr5)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    const std::string urdf = std::string(NSS_ROBOTS) + "/ur5/ur5.urdf";
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand --objects " + lib + " -o " + path("g.json")).status, 0);
    std::ofstream(path("scene.json")) << R"({"objects": [{"name": "table", "pose": [-0.55, -0.1, 0, 0, 0, 0, 1], "box": [0.6, 0.8, 0.04]}]})";
    const std::string robot = " --robot " + urdf + " --base base --tip tool0 --scene " + path("scene.json");
    const std::string cup = " --fixed-pose -0.45,-0.1,0.07,0.7071068,0,0,0.7071068";
    Outcome r = run("reach " + path("g.json") + robot + cup + " --count 300 --seed 3 -o " + path("reach.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    int reachable = -1, of = -1;
    double percent = -1, seconds = -1;
    ASSERT_EQ(std::sscanf(r.out.c_str(), "reachable %d of %d (%lf%%) in %lf s", &reachable, &of, &percent, &seconds), 4) << r.out;
    EXPECT_EQ(of, 300);
    EXPECT_GT(reachable, 150);
    EXPECT_NEAR(percent, 100.0 * reachable / 300, 0.05);
    // Each row: the pose, reachable, why not, the joints where reached (their FK at the pose).
    nss::RobotModel model = nss::loadUrdf(urdf);
    nss::KinematicChain chain = nss::makeChain(model, "base", "tool0");
    const nss::Pose fixed = nss::Pose::fromQuat(nss::Quat(0.7071068, 0.7071068, 0, 0), nss::Vec3(-0.45, -0.1, 0.07));
    std::istringstream in(slurp(path("reach.csv")));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "x,y,z,qx,qy,qz,qw,reachable,why,shoulder_pan_joint,shoulder_lift_joint,elbow_joint,wrist_1_joint,wrist_2_joint,"
                    "wrist_3_joint");
    int rows = 0, yes = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
        if (line.back() == ',') cells.push_back("");
        ASSERT_EQ(cells.size(), 15u) << line;
        ++rows;
        const nss::Pose pose = nss::Pose::fromQuat(nss::Quat(std::stod(cells[6]), std::stod(cells[3]), std::stod(cells[4]), std::stod(cells[5])),
                                                   nss::Vec3(std::stod(cells[0]), std::stod(cells[1]), std::stod(cells[2])));
        if (cells[7] == "1") {
            ++yes;
            EXPECT_EQ(cells[8], "");
            Eigen::VectorXd q(6);
            for (int k = 0; k < 6; ++k) q[k] = std::stod(cells[size_t(9 + k)]);
            const nss::Pose at = fixed.inverse() * nss::forwardKinematics(chain, q);
            EXPECT_LT((at.t - pose.t).norm(), 1e-4) << line;
        } else {
            EXPECT_EQ(cells[7], "0");
            EXPECT_FALSE(cells[8].empty()) << line;
            for (int k = 9; k < 15; ++k) EXPECT_EQ(cells[size_t(k)], "") << line;
        }
    }
    EXPECT_EQ(rows, 300);
    EXPECT_EQ(yes, reachable);
    // --json: the same counts, and why the others failed, counted.
    Outcome j = run("reach " + path("g.json") + robot + cup + " --count 300 --seed 3 --json --threads 1");
    ASSERT_EQ(j.status, 0) << j.err;
    const nss::Json out = nss::Json::parse(j.out);
    EXPECT_EQ(out["reachable"].get<int>(), reachable);
    EXPECT_EQ(out["count"].get<int>(), 300);
    EXPECT_NEAR(out["share"].get<double>(), percent, 1e-9);
    EXPECT_GE(out["seconds"].get<double>(), 0);
    long failed = 0;
    for (const auto& [why, n] : out["why"].items()) failed += n.get<long>();
    EXPECT_EQ(failed, 300 - reachable);
    // A wall between the robot and the cup: every pose collides with it.
    std::ofstream(path("wall.json")) << R"({"objects": [{"name": "wall", "pose": [-0.3, 0, 0.5, 0, 0, 0, 1], "box": [0.02, 3, 3]}]})";
    Outcome w = run("reach " + path("g.json") + " --robot " + urdf + " --base base --tip tool0 --scene " + path("wall.json") + cup +
                    " --count 200 --json");
    ASSERT_EQ(w.status, 0) << w.err;
    const nss::Json walled = nss::Json::parse(w.out);
    EXPECT_LT(walled["reachable"].get<int>(), 5);
    EXPECT_NE(walled["why"].dump().find("wall"), std::string::npos) << w.out;
    // --place: from a cup 1.3 m away, the search over the table finds a placement the arm reaches.
    Outcome p = run("reach " + path("g.json") + robot + " --fixed-pose -1.3,-0.1,0.07,0.7071068,0,0,0.7071068 --count 200 --place -0.8,-0.4,-0.3,0.2");
    ASSERT_EQ(p.status, 0) << p.err;
    EXPECT_NE(p.out.find("reachable 0 of 200 (0.0%)"), std::string::npos) << p.out;
    const size_t at = p.out.find("best placement ");
    ASSERT_NE(at, std::string::npos) << p.out;
    double x = 0, y = 0, z = 0, best = 0;
    ASSERT_EQ(std::sscanf(p.out.c_str() + at, "best placement %lf,%lf,%lf,%*f,%*f,%*f,%*f: %lf%%", &x, &y, &z, &best), 4) << p.out;
    EXPECT_TRUE(x >= -0.8 && x <= -0.3 && y >= -0.4 && y <= 0.2) << p.out;
    EXPECT_NEAR(z, 0.07, 1e-9);
    EXPECT_GT(best, 50);
    // Bad arguments: one line naming the option.
    for (const char* bad : {" --place 1,2,3", " --place 0,0,-1,1", " --count 0"}) {
        Outcome b = run("reach " + path("g.json") + robot + cup + bad);
        EXPECT_EQ(b.status, 2) << bad;
        EXPECT_NE(b.err.find(std::string(bad).substr(1, 7)), std::string::npos) << b.err;
    }
}

TEST_F(Cli, SequenceOfSkillsOnTheUr5)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    for (auto [skill, fixed, constrained] : {std::tuple{"grasp", "Cup", "Hand"}, std::tuple{"move", "Table", "Cup"}, std::tuple{"place", "Table", "Bottle"}})
        ASSERT_EQ(run(std::string("fit ") + NSS_DEMOS + "/" + skill + ".csv --fixed " + fixed + " --constrained " + constrained +
                      " --objects " + lib + " -o " + path(std::string(skill) + ".json")).status, 0);
    // Cup and table upright (their y along the robot's z) in front of the arm.
    const std::string upright = "0.7071068, 0, 0, 0.7071068]";
    std::ofstream(path("tea.json")) << R"({"robot": ")" << NSS_ROBOTS << R"(/ur5/ur5.urdf", "base": "base", "tip": "tool0",
      "steps": [ {"name": "grasp the cup", "skill": "grasp.json", "fixed_pose": [-0.45, -0.1, 0.07, )" << upright << R"(},
                 {"name": "move it", "skill": "move.json", "fixed_pose": [-0.45, -0.1, 0.0, )" << upright << R"(},
                 {"name": "place the bottle", "skill": "place.json", "fixed_pose": [-0.45, -0.1, 0.0, )" << upright << R"(} ]})";
    Outcome r = run("sequence " + path("tea.json") + " -o " + path("plan.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("solved 3 of 3 steps"), std::string::npos) << r.err;
    nss::RobotModel robot = nss::loadUrdf(std::string(NSS_ROBOTS) + "/ur5/ur5.urdf");
    nss::KinematicChain chain = nss::makeChain(robot, "base", "tool0");
    std::istringstream in(slurp(path("plan.csv")));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line.substr(0, 10), "step,name,");
    const char* skills[] = {"grasp.json", "move.json", "place.json"};
    const double z[] = {0.07, 0.0, 0.0};
    int rows = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
        ASSERT_EQ(cells.size(), 15u);
        Eigen::VectorXd q(6);
        for (int k = 0; k < 6; ++k) q[k] = std::stod(cells[size_t(2 + k)]);
        const nss::Pose fixed = nss::Pose::fromQuat(nss::Quat(0.7071068, 0.7071068, 0, 0), nss::Vec3(-0.45, -0.1, z[rows]));
        nss::Skill s = nss::readSkillFile(path(skills[rows]));
        nss::PoseResidual res = s.nullspace->residual(fixed.inverse() * nss::forwardKinematics(chain, q), true);
        EXPECT_LT(res.translation, 1e-4) << line;
        EXPECT_LT(res.rotation, 1e-4) << line;
        ++rows;
    }
    EXPECT_EQ(rows, 3);
    // A step out of reach fails the sequence, naming the step; no plan is written.
    std::ofstream(path("far.json")) << R"({"robot": ")" << NSS_ROBOTS << R"(/ur5/ur5.urdf", "base": "base", "tip": "tool0",
      "steps": [ {"name": "grasp", "skill": "grasp.json", "fixed_pose": [-0.45, -0.1, 0.07, )" << upright << R"(},
                 {"name": "too far", "skill": "move.json", "fixed_pose": [3, 0, 0, 0, 0, 0, 1]} ]})";
    Outcome far = run("sequence " + path("far.json") + " -o " + path("far.csv"));
    EXPECT_EQ(far.status, 1);
    EXPECT_NE(far.err.find("step 2 (too far) has no solution: out of reach"), std::string::npos) << far.err;
    EXPECT_FALSE(fs::exists(path("far.csv")));
    // A step without its fixed pose is a bad file naming the step's line.
    std::ofstream(path("nopose.json")) << R"({"robot": ")" << NSS_ROBOTS << R"(/ur5/ur5.urdf", "base": "base", "tip": "tool0",
      "steps": [
        {"name": "grasp", "skill": "grasp.json"} ]})";
    Outcome nopose = run("sequence " + path("nopose.json"));
    EXPECT_EQ(nopose.status, 3);
    EXPECT_EQ(nopose.err, path("nopose.json") + ":3: missing field 'fixed_pose' ([x, y, z, qx, qy, qz, qw])\n");
}

TEST_F(Cli, SolveTheGraspForTheICubLeftArmWithTorso)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    const std::string urdf = std::string(NSS_ROBOTS) + "/icub/icub_upper_body.urdf";
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand --objects " + lib + " -o " + path("g.json")).status, 0);
    // The cup upright 30 cm in front of the iCub (its root: x backwards, z up), left of the midline; the
    // demonstrator's hand frame sits in the palm frame turned half a turn about its x.
    Outcome r = run("solve " + path("g.json") + " --robot " + urdf + " --base root_link --tip l_hand_dh_frame --tcp 0,0,0,1,0,0,0" +
                    " --fixed-pose -0.3,-0.1,0.1,0.7071068,0,0,0.7071068 --count 10 --seed 2 -o " + path("sol.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.substr(r.err.rfind("solved")), "solved 10 of 10\n");
    std::istringstream in(slurp(path("sol.csv")));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line.substr(0, 12), "torso_pitch,");  // torso 3 + arm 7, then the pose
    int rows = 0;
    while (std::getline(in, line)) rows += std::count(line.begin(), line.end(), ',') == 16;
    EXPECT_EQ(rows, 10);
}

TEST_F(Cli, FitWritesAProjectTheEditorOpens)
{
    fs::create_directories(dir / "projects");
    fs::create_directories(dir / "takes");
    ASSERT_EQ(run("synth grasp --seed 5 -o " + path("takes/grasp.csv")).status, 0);
    Outcome fit = run("fit " + path("takes/grasp.csv") + " --fixed Cup --constrained Hand --project " +
                      path("projects/grasp.nssproj") + " -o " + path("grasp.skill.json"));
    ASSERT_EQ(fit.status, 0) << fit.err;
    const nss::Json j = nss::readJsonFile(path("projects/grasp.nssproj"));
    const nss::ProjectData p = nss::projectFromJson(j, "grasp.nssproj");
    ASSERT_EQ(p.takes.size(), 1u);
    EXPECT_EQ(p.takes[0], "../takes/grasp.csv");  // relative to the project's folder
    EXPECT_EQ(p.fixed, "Cup");
    EXPECT_EQ(p.constrained, "Hand");
    EXPECT_FALSE(p.segments.empty());
    EXPECT_EQ(p.skill["nullspace"], nss::readJsonFile(path("grasp.skill.json"))["nullspace"]);
    // A project that names a version this build does not read is refused with the file's name.
    nss::Json future = j;
    future["version"] = 2;
    EXPECT_THROW(nss::projectFromJson(future, "f.nssproj"), nss::InputError);
    nss::Json badSegment = j;
    badSegment["segments"][0]["take"] = 3;
    EXPECT_THROW(nss::projectFromJson(badSegment, "f.nssproj"), nss::InputError);
}

TEST_F(Cli, InferIsFitWithObjects)
{
    const std::string lib = std::string(NSS_DEMOS) + "/../objects/objects.json";
    Outcome r = run("infer " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand --objects " + lib +
                    " -o " + path("g.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    const nss::Skill s = nss::readSkillFile(path("g.json"));
    ASSERT_FALSE(s.constraints.empty());
    EXPECT_EQ(nss::describe(s.constraints.front()), "Concentric(Hand/grasp_axis, Cup/axis)");
}

TEST_F(Cli, TheBundledTeaTaskSolvesOnTheUr5) { expectTeaTaskSolves("tea.ur5.json", "shoulder_pan_joint"); }

// The iCub's left arm and torso (10 DoF) from its root link, the demonstrator's hand mapped onto
// the iKin palm frame (half a turn about x: the palm's z leaves the back of the hand).
TEST_F(Cli, TheBundledTeaTaskSolvesOnTheICub)
{
    expectTeaTaskSolves("tea.icub.json", "torso_pitch,torso_roll,torso_yaw,l_shoulder_pitch");
}

TEST_F(Cli, FileNamesThatAreNotUtf8AreUsedAndNeverBreakTheJson)
{
    const std::string take = path("take-\xff.csv"), skill = path("skill-\xfe.json");
    ASSERT_EQ(run("synth grasp -o '" + take + "'").status, 0);
    Outcome fit = run("fit '" + take + "' --fixed Cup --constrained Hand -o '" + skill + "'");
    EXPECT_EQ(fit.status, 0) << fit.err;
    EXPECT_NE(fit.err.find("not valid UTF-8"), std::string::npos) << fit.err;
    const nss::Json doc = nss::Json::parse(slurp(skill));  // valid JSON, the name shown with U+FFFD
    EXPECT_NE(doc.dump().find("take-\xef\xbf\xbd.csv"), std::string::npos);
    EXPECT_EQ(run("sample '" + skill + "' --count 3").status, 0);
    // A project refers to its takes by name: one JSON cannot hold is refused, and nothing is written.
    Outcome proj = run("fit '" + take + "' --fixed Cup --constrained Hand --project " + path("p.nssproj"));
    EXPECT_EQ(proj.status, 3) << proj.err;
    EXPECT_EQ(proj.err.rfind(take + ": ", 0), 0u) << proj.err;
    EXPECT_FALSE(fs::exists(path("p.nssproj")));
}

TEST_F(Cli, ATwoGigabyteTakeUnderAMemoryLimitIsRefusedNotKilled)
{
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: an address-space limit cannot apply";
#else
    // A real take padded with zeros to 2 GB (sparse), fitted with 1 GB of address space.
    const std::string take = path("huge.csv");
    ASSERT_EQ(run("synth grasp -o " + take).status, 0);
    fs::resize_file(take, size_t(2) << 30);
    std::ofstream(path("keep.json")) << "previous\n";
    Outcome r = run("fit " + take + " --fixed Cup --constrained Hand -o " + path("keep.json"), "prlimit --as=1073741824 ");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_EQ(r.err.rfind(take + ":", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("GB are available"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(slurp(path("keep.json")), "previous\n");
#endif
}

TEST_F(Cli, AFullDiskIsAnErrorAndTheOldOutputStays)
{
    // A file-size limit makes every write past 1 kB fail, as a full disk does.
    ASSERT_EQ(run("synth grasp -o " + path("g.csv")).status, 0);
    std::ofstream(path("keep.json")) << "previous\n";
    Outcome r = run("fit " + path("g.csv") + " --fixed Cup --constrained Hand -o " + path("keep.json"), "prlimit --fsize=1024 ");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find(path("keep.json") + ": cannot write: File too large"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(path("keep.json")), "previous\n");
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();
}

TEST_F(Cli, SolveAndRenderARobotAsItsPackageShipsIt)
{
    // The upstream-style fixture: xacro-expanded, meshes found by each route but the camera's; the SRDF
    // beside urdf/ is found and used.
    const std::string upstream = data("urdf/upstream");
    const std::string urdf = upstream + "/ws/src/nss_arm_description/urdf/arm.urdf";
    // (LeakSanitizer cannot follow Mesa's JIT code, so render runs without its leak report under ASan.)
    const std::string env = "ROS_PACKAGE_PATH=" + upstream + "/ros_path AMENT_PREFIX_PATH=" + upstream + "/ament_prefix NSS_CACHE_DIR=" +
                            path("cache") + " ASAN_OPTIONS=detect_leaks=0 ";
    ASSERT_EQ(run("fit " + std::string(NSS_DEMOS) + "/grasp.csv --fixed Cup --constrained Hand -o " + path("g.json")).status, 0);
    const std::string robot = " --robot " + urdf + " --package-path " + upstream + "/extra_path --base base_link --tip tool";
    const std::string cup = " --fixed-pose 0.3,0,0.15,0.7071068,0,0,0.7071068";
    Outcome r = run("solve " + path("g.json") + robot + cup + " --count 5 -o " + path("sol.csv"), env);
    EXPECT_NE(r.err.find("using the SRDF " ), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("warning: link 'camera': mesh 'package://nss_camera_description/meshes/camera.dae' not found"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("nss_tool_meshes"), std::string::npos) << r.err;  // the other routes resolved
    EXPECT_NE(r.err.find("by the nullspace search"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1).rfind("solved ", 0), 0u) << r.err;
    EXPECT_TRUE(fs::is_directory(path("cache")));  // the collision matrix was cached there
    // Real xacro content is refused with its line, exit 3.
    Outcome x = run("solve " + path("g.json") + " --robot " + data("urdf/xacro_find.urdf") + " --base a --tip a" + cup);
    EXPECT_EQ(x.status, 3);
    EXPECT_EQ(x.err, data("urdf/xacro_find.urdf") + ":7: xacro content ($(...) in mesh/@filename = \"$(find arm_description)/meshes/a.stl\"): "
                         "expand it first (xacro FILE > robot.urdf)\n");
#if !NSS_WITH_EDITOR
    // A headless build has render, saying it was not built (exit 1), writing nothing.
    Outcome absent = run("render " + path("g.json") + robot + cup + " -o " + path("shot.png"));
    EXPECT_EQ(absent.status, 1);
    EXPECT_NE(absent.err.find("render was not built"), std::string::npos) << absent.err;
    EXPECT_FALSE(fs::exists(path("shot.png")));
    return;
#endif
    // render draws it (needs a display: ctest runs under xvfb-run).
    if (!std::getenv("DISPLAY")) {
        if (std::getenv("NSS_REQUIRE_GL")) FAIL() << "no DISPLAY although NSS_REQUIRE_GL is set";
        GTEST_SKIP() << "no display for render";
    }
    Outcome shot = run("render " + path("g.json") + robot + cup + " --size 320x240 -o " + path("shot.png"), env);
    ASSERT_EQ(shot.status, 0) << shot.err;
    EXPECT_NE(shot.err.find("link 'camera' is drawn from its collision geometry"), std::string::npos) << shot.err;
    const std::string png = slurp(path("shot.png"));
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    auto be32 = [&](size_t at) { return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
                                        (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3])); };
    EXPECT_EQ(be32(16), 320u);  // IHDR width and height
    EXPECT_EQ(be32(20), 240u);
    Outcome bare = run("render " + path("g.json") + " -o " + path("none.png"), "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM ");
    EXPECT_EQ(bare.status, 1);
    EXPECT_NE(bare.err.find("xvfb-run"), std::string::npos) << bare.err;
    EXPECT_FALSE(fs::exists(path("none.png")));
}

TEST_F(Cli, InfoSaysWhatATakeHoldsAndWhatACutTakeMisses)
{
    Outcome whole = run("info " + std::string(NSS_DEMOS) + "/grasp.csv --json");
    ASSERT_EQ(whole.status, 0) << whole.err;
    const nss::Json j = nss::Json::parse(whole.out);
    EXPECT_EQ(j["format"], "motive-csv");
    EXPECT_GT(j["frames"].get<long>(), 100);
    EXPECT_GT(j["rate_hz"].get<double>(), 0);
    ASSERT_GE(j["rigid_bodies"].size(), 2u);
    for (const auto& b : j["rigid_bodies"]) {
        EXPECT_GT(b["tracked_frames"].get<long>(), 0);
        EXPECT_LE(b["tracked_frames"].get<long>(), j["frames"].get<long>());
    }
    EXPECT_TRUE(j["warnings"].empty());
    Outcome cut = run("info " + data("motive/cut_short.csv") + " --json");
    ASSERT_EQ(cut.status, 0) << cut.err;
    const nss::Json c = nss::Json::parse(cut.out);
    EXPECT_EQ(c["frames"], 1);
    EXPECT_EQ(c["first_frame"], 1);
    ASSERT_EQ(c["warnings"].size(), 2u);
    EXPECT_NE(c["warnings"][1].get<std::string>().find("frames 2-190951 are missing"), std::string::npos) << c["warnings"];
    Outcome person = run("info " + data("motive/cut_short.csv"));
    EXPECT_EQ(person.status, 0);
    EXPECT_NE(person.out.find("1 frames (1-1) at 100 Hz, Meters"), std::string::npos) << person.out;
    EXPECT_NE(person.out.find("frames 2-190951 are missing"), std::string::npos) << person.out;
    EXPECT_EQ(run("info " + data("motive/bad_units.csv")).status, 3);
}
