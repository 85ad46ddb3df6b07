#pragma once
// Shared pieces of the headless commands: registration, exit codes, parsing of POSE-like arguments.
#include "nullspace_studio/pose.h"

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace nss::cli {

enum ExitCode { Done = 0, JobFailed = 1, BadUsage = 2, BadInput = 3 };

// A subcommand: registers its options on the parser and returns the action to run if chosen.
using Action = std::function<int()>;
Action addFitCommand(CLI::App& app);
Action addSampleCommand(CLI::App& app);
Action addDistanceCommand(CLI::App& app);
Action addSynthCommand(CLI::App& app);
Action addMeshFitCommand(CLI::App& app);
Action addRetargetCommand(CLI::App& app);
Action addSolveCommand(CLI::App& app);
Action addSequenceCommand(CLI::App& app);
Action addInfoCommand(CLI::App& app);
Action addExportCommand(CLI::App& app);
Action addReachCommand(CLI::App& app);

// Parses n comma-separated numbers (locale-independent); throws std::invalid_argument naming `what`.
std::vector<double> parseNumbers(const std::string& text, size_t n, const std::string& what);
Pose parsePose(const std::string& text, const std::string& what);  // x,y,z,qx,qy,qz,qw
// Writes a command's result to the -o file (atomically) or, without one, to stdout.
void emit(const std::string& output, const std::string& text);
// One SOLUTIONS.csv row: joint values, then the reached pose x,y,z,qx,qy,qz,qw.
std::string formatSolutionRow(const Eigen::VectorXd& q, const Pose& reached);
// One POSES.csv row x,y,z,qx,qy,qz,qw (qw >= 0), with its line end.
std::string formatPoseRow(const Pose& p);
// Shortest round-trip text of a double.
std::string formatNumber(double v);

} // namespace nss::cli
