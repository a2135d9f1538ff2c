#include "eval/kitti/input_warnings.hpp"

#include <iostream>
#include <mutex>
#include <set>

namespace slammot::eval {

namespace {

void printToStderr(const std::string& message) {
  std::cerr << "slammot: warning: " << message << "\n";
}

struct State {
  std::mutex mutex;
  InputWarningSink sink = printToStderr;
  std::set<std::string> seen;
};

State& state() {
  static State s;
  return s;
}

}  // namespace

void warnInput(const std::string& message) {
  State& s = state();
  InputWarningSink sink;
  {
    const std::lock_guard<std::mutex> lock(s.mutex);
    if (!s.seen.insert(message).second) return;
    sink = s.sink;
  }
  sink(message);
}

InputWarningSink setInputWarningSink(InputWarningSink sink) {
  State& s = state();
  const std::lock_guard<std::mutex> lock(s.mutex);
  InputWarningSink previous = std::move(s.sink);
  s.sink = sink ? std::move(sink) : InputWarningSink(printToStderr);
  s.seen.clear();  // a new sink (a new test) hears every warning again
  return previous;
}

}  // namespace slammot::eval
