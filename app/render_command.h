#pragma once
// The `render` command: built with the editor (it draws with the editor's 3D view).
#include "cli_common.h"

namespace nss::cli {

Action addRenderCommand(CLI::App& app, int argc, char** argv);

} // namespace nss::cli
