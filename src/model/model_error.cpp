#include "model/model_error.hpp"

#include "core/error.hpp"
#include "core/text.hpp"

namespace wmr {

void refuse(const RobotDescription& robot, std::string_view kind, const std::string& name, int line,
            const std::string& problem) {
  std::string message = shown(robot.source.string(), 200);
  if (line > 0) message += ":" + std::to_string(line);
  throw InputError(message + ": " + std::string(kind) + " \"" + shown(name) + "\": " + problem);
}

void refuse(const RobotDescription& robot, const std::string& problem) {
  throw InputError(shown(robot.source.string(), 200) + ": " + problem);
}

}  // namespace wmr
