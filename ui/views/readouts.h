// Read-outs the workbench shows as text (the Bode window's peak line, the last text copied from a
// result table), published by key so that the browser tests read exactly what a user reads
// (web/main.cc puts them into window.ewStatus().readouts).
#pragma once

#include <map>
#include <string>

namespace ew::ui {

void PublishReadout(const std::string& key, const std::string& text);
const std::map<std::string, std::string>& Readouts();

}  // namespace ew::ui
