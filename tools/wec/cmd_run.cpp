#include "tools/wec/commands.hpp"

namespace wec::cli {
void register_sph_commands(CLI::App& /*app*/) {}
}  // namespace wec::cli
