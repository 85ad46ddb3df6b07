// nullspace-studio: with a command, runs it headless (no display needed); with no command, or with
// files to open, starts the editor (in a build that has it: NSS_WITH_EDITOR).
#include "cli_common.h"
#include "render_command.h"
#if NSS_WITH_EDITOR
#include "window/editor_app.h"
#endif

#include "nullspace_studio/error.h"

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <iterator>

namespace {

const char* const kCommands[] = {"fit", "sample", "distance", "synth", "mesh-fit", "retarget", "solve", "reach", "sequence", "render", "info", "export"};

// The editor opens when no command is named: no arguments, or only existing files (a take, a
// project...), and only where there is a display; otherwise the arguments are a command line (and a
// bare word that is neither a command nor a file is a usage error).
bool wantsEditor(int argc, char** argv, bool needsDisplay = true)
{
    const bool display = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY") || std::getenv("QT_QPA_PLATFORM");
    if (needsDisplay && !display) return false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a.empty() || a[0] == '-' || !std::filesystem::is_regular_file(a)) return false;
        for (const char* c : kCommands)
            if (a == c) return false;
    }
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    using namespace nss::cli;
    // A file-size limit (or quota) makes writes fail with EFBIG, reported like a full disk, instead of
    // the signal killing the program with a half-written temporary file.
    std::signal(SIGXFSZ, SIG_IGN);
#if NSS_WITH_EDITOR
    if (wantsEditor(argc, argv)) return nss::gui::runEditor(argc, argv);
#else
    if (argc > 1 && wantsEditor(argc, argv, false)) {
        std::cerr << "nullspace-studio: the editor was not built (-DNSS_BUILD_EDITOR=OFF): give a command (see --help)\n";
        return BadUsage;
    }
#endif
    CLI::App app{"Nullspace Studio: learn robot skills from demonstrations as geometric nullspaces"};
    app.set_version_flag("--version", std::string("nullspace-studio ") + NSS_VERSION);
    app.require_subcommand(1);
    app.footer(NSS_WITH_EDITOR ? "Without a command (or with files to open), nullspace-studio starts the editor."
                               : "This build has no editor (-DNSS_BUILD_EDITOR=OFF): every command but render.");
    Action actions[] = {addFitCommand(app), addSampleCommand(app), addDistanceCommand(app), addSynthCommand(app),
                        addMeshFitCommand(app), addRetargetCommand(app), addSolveCommand(app), addReachCommand(app),
                        addSequenceCommand(app), addRenderCommand(app, argc, argv), addInfoCommand(app),
                        addExportCommand(app)};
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
    const char* const* names = kCommands;
    for (size_t k = 0; k < std::size(kCommands); ++k) {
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
