// `render` in a build without the editor (-DNSS_BUILD_EDITOR=OFF): the command exists, takes any
// arguments, and says it was not built (exit 1), so scripts get a clear answer instead of a usage error.
#include "render_command.h"

#include "nullspace_studio/error.h"

namespace nss::cli {

Action addRenderCommand(CLI::App& app, int, char**)
{
    CLI::App* cmd = app.add_subcommand("render", "Draw the 3D view to a PNG (not in this build: it has no editor)");
    cmd->allow_extras();
    cmd->prefix_command();
    return [] () -> int {
        throw JobError("render was not built: this nullspace-studio was built without the editor "
                       "(-DNSS_BUILD_EDITOR=OFF); render with a build that has it");
    };
}

} // namespace nss::cli
