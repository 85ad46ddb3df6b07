// nullspace-studio: the command-line entry point. Headless commands run without any display.
#include "cli_common.h"

#include "nss/error.h"

#include <iostream>
#include <iterator>

int main(int argc, char** argv)
{
    using namespace nss::cli;
    CLI::App app{"Nullspace Studio: learn robot skills from demonstrations as geometric nullspaces"};
    app.set_version_flag("--version", std::string("nullspace-studio ") + NSS_VERSION);
    app.require_subcommand(1);
    Action actions[] = {addFitCommand(app), addSampleCommand(app), addDistanceCommand(app), addSynthCommand(app),
                        addMeshFitCommand(app), addRetargetCommand(app), addSolveCommand(app),
                        addSequenceCommand(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "nullspace-studio: " << e.what() << " (see --help)\n";
        return BadUsage;
    }
    const char* names[] = {"fit", "sample", "distance", "synth", "mesh-fit", "retarget", "solve", "sequence"};
    for (size_t k = 0; k < std::size(names); ++k) {
        if (!app.got_subcommand(names[k])) continue;
        try {
            return actions[k]();
        } catch (const nss::InputError& e) {
            std::cerr << e.message() << "\n";
            return BadInput;
        } catch (const nss::JobError& e) {
            std::cerr << "nullspace-studio " << names[k] << ": " << e.what() << "\n";
            return JobFailed;
        } catch (const std::invalid_argument& e) {
            std::cerr << "nullspace-studio " << names[k] << ": " << e.what() << "\n";
            return BadUsage;
        } catch (const std::exception& e) {
            std::cerr << "nullspace-studio " << names[k] << ": internal error: " << e.what() << "\n";
            return JobFailed;
        }
    }
    return BadUsage;
}
