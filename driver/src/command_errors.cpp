#include "driver/command_errors.hpp"

#include <algorithm>
#include <stdexcept>

#include "driver/run/edit_distance.hpp"
#include "sim/scenario/scenario.hpp"

namespace slammot::driver {

bool isConfigurationError(const std::exception& e) {
  return dynamic_cast<const sim::ScenarioError*>(&e) != nullptr ||
         dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
}

std::string unknownCommandMessage(int argc, char** argv, const std::vector<std::string>& commands) {
  if (argc >= 2 && argv[1][0] == '-') return {};
  const std::string word = argc >= 2 ? argv[1] : "";
  std::string list, best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& name : commands) {
    if (name == word) return {};
    list += (list.empty() ? "" : ", ") + name;
    const std::size_t d = editDistance(word, name);
    if (!word.empty() && d < best_d) best_d = d, best = name;
  }
  std::string message;
  if (word.empty())
    message = "slammot: error: no command given\n";
  else
    message = "slammot: error: unknown command '" + word + "'" +
              (best.empty() ? "" : " (did you mean '" + best + "'?)") + "\n";
  return message + "slammot: commands: " + list + " (slammot --help)\n";
}

}  // namespace slammot::driver
