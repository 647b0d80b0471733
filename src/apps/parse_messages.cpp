#include "apps/parse_messages.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <optional>

#include "core/text.hpp"

namespace wmr {

namespace {

// "-5", "-.5", "-1e3": an argument that is a negative number, not an option.
bool looks_negative(const std::string& argument) {
  return argument.size() >= 2 && argument[0] == '-' &&
         (std::isdigit(static_cast<unsigned char>(argument[1])) || argument[1] == '.');
}

// The part of `text` after `prefix`, if it starts so.
std::optional<std::string> after(const std::string& text, const std::string& prefix) {
  if (text.rfind(prefix, 0) != 0) return std::nullopt;
  return text.substr(prefix.size());
}

}  // namespace

std::string parse_error_message(const CLI::ParseError& e, const CLI::App* command) {
  const std::string what = e.what();
  const std::string name = command ? "wmr " + command->get_name() : "wmr";
  const std::string help = " (see `" + name + " --help`)";
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    if (!command) return "wmr: give a command: run, sweep, compare, validate or keys" + help;
    if (const std::string tail = " is required"; what.ends_with(tail)) {
      const std::string missing = what.substr(0, what.size() - tail.size());
      if (missing == "scenario") return name + ": give the scenario file (YAML)" + help;
      return name + ": " + missing + " is missing" + help;
    }
  } else if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const std::string option = what.substr(0, what.find(':'));
    if (what.find("At Most") != std::string::npos) {
      return name + ": " + option + " is given more than once; give it once" + help;
    }
    const std::size_t to = what.find(" arguments to ");
    const std::string who =
        to == std::string::npos ? option : what.substr(to + 14, what.find(',', to) - to - 14);
    return name + ": " + who + " needs a value" + help;
  } else if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::size_t colon = what.find(": ");
    std::vector<std::string> extras;
    if (colon != std::string::npos) {
      std::istringstream words(what.substr(colon + 2));
      for (std::string word; words >> word;) extras.push_back(word);
    }
    for (const std::string& extra : extras) {
      if (looks_negative(extra)) {
        std::string message = name + ": " + shown(extra);
        message +=
            " is not an option: a list of values is one argument, values starting with '-' "
            "included; write --values -1,-5 or --values=-1,-5 (no spaces)";
        return message + help;
      }
    }
    for (const std::string& extra : extras) {
      if (extra.size() > 1 && extra[0] == '-') {
        std::string message = name + ": unknown option ";
        message += shown(extra);
        return message + help;
      }
    }
    std::string joined;
    for (const std::string& extra : extras) joined += (joined.empty() ? "" : " ") + shown(extra);
    return name + ": unexpected argument" + (extras.size() > 1 ? "s " : " ") + joined + help;
  } else if (dynamic_cast<const CLI::ConversionError*>(&e)) {
    if (const auto rest = after(what, "Could not convert: ")) {
      const std::size_t eq = rest->find(" = ");
      if (eq != std::string::npos) {
        return name + ": " + rest->substr(0, eq) + ": cannot read \"" +
               shown(rest->substr(eq + 3)) + "\" as a whole number" + help;
      }
    }
    return name + ": a value cannot be read: " + shown(what) + help;
  }
  return name + ": the command line cannot be read: " + shown(what) + help;
}

}  // namespace wmr
