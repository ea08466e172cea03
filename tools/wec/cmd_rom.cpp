#include "tools/wec/commands.hpp"

namespace wec::cli {
void register_rom_commands(CLI::App& /*app*/) {}
}  // namespace wec::cli
