#include "views/readouts.h"

namespace ew::ui {

namespace {
std::map<std::string, std::string>& Store() {
  static std::map<std::string, std::string> store;
  return store;
}
}  // namespace

void PublishReadout(const std::string& key, const std::string& text) { Store()[key] = text; }
const std::map<std::string, std::string>& Readouts() { return Store(); }

}  // namespace ew::ui
