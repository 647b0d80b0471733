#pragma once

#include <string>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace wmr {

/// Our message for a CLI11 parse error, in place of CLI11's own wording (that of CLI11 2.x,
/// read from its text: CLI11 gives no structured details). `command` is the subcommand parsed,
/// or null.
std::string parse_error_message(const CLI::ParseError& e, const CLI::App* command);

}  // namespace wmr
